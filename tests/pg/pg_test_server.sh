#!/usr/bin/env bash
# A throw-away PostgreSQL server for the tests and benchmarks (issue 15).
#
#   pg_test_server.sh start DIR [OWNER_PID] [--durable]   prints the port; the admin URI is
#                                                         postgresql://vigiltest:<DIR/password>@127.0.0.1:<port>/postgres
#   pg_test_server.sh stop DIR                            stops it (immediately) and removes DIR
#   pg_test_server.sh crash DIR                           pg_ctl stop -m immediate (a power cut, as
#                                                         far as the server knows), DIR kept
#   pg_test_server.sh restart DIR                         pg_ctl start again after a crash
#   pg_test_server.sh standby DIR PRIMARY_DIR [OWNER_PID] a synchronous hot standby of the server in
#                                                         PRIMARY_DIR (pg_basebackup -R), prints its port
#   pg_test_server.sh promote DIR                         the standby takes writes
#
# initdb runs in DIR/data as an unprivileged user (the server refuses root): the caller when it
# is not root, else vigil-pgtest (made by packaging/install-deps.sh) or nobody. The socket
# lives in DIR, TCP listens on a free port of 127.0.0.1 only, passwords are SCRAM. Unless
# --durable, fsync is off (unit tests; the crash benchmark keeps it on). With OWNER_PID a
# watchdog stops the server when that process is gone, so a crashed or killed test never
# leaves a server behind.
set -euo pipefail

pg_bin=${VIGIL_PG_BIN:-$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)}
if [ -z "$pg_bin" ] || [ ! -x "$pg_bin/initdb" ]; then
  echo "pg_test_server: no PostgreSQL server binaries (install the postgresql package: packaging/install-deps.sh)" >&2
  exit 2
fi

as_user() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u "$run_user" -- "$@"; else "$@"; fi
}
pick_user() {
  if [ "$(id -u)" -ne 0 ]; then run_user=$(id -un)
  elif id vigil-pgtest >/dev/null 2>&1; then run_user=vigil-pgtest
  else run_user=nobody; fi
}

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

start_server() {
  local dir=$1 port=$2
  as_user "$pg_bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 -s \
    -o "-k $dir -p $port -h 127.0.0.1 $(cat "$dir/options")" start >/dev/null
}

cmd=${1:-}; dir=${2:-}
[ -n "$cmd" ] && [ -n "$dir" ] || { echo "usage: $0 start|stop|crash|restart|standby|promote DIR [OWNER_PID] [--durable]" >&2; exit 2; }
pick_user
case "$cmd" in
  start)
    owner=${3:-}; durable=${4:-}
    [ "$owner" = "--durable" ] && { durable=--durable; owner=; }
    mkdir -p "$dir"
    chmod 0755 "$dir"
    [ "$(id -u)" -eq 0 ] && chown "$run_user" "$dir"
    as_user test -x "$dir" || { echo "pg_test_server: $run_user cannot enter $dir (make its parents traversable)" >&2; exit 2; }
    head -c 18 /dev/urandom | base64 | tr '+/' 'xy' >"$dir/password"
    chmod 0644 "$dir/password"
    as_user "$pg_bin/initdb" -D "$dir/data" -U vigiltest --pwfile="$dir/password" --auth=scram-sha-256 \
      -E UTF8 --no-locale --no-sync >"$dir/initdb.log" 2>&1 || { cat "$dir/initdb.log" >&2; exit 1; }
    opts="-c max_connections=60 -c shared_buffers=32MB -c max_wal_senders=4 -c wal_level=replica"
    [ "$durable" = "--durable" ] || opts="$opts -c fsync=off -c synchronous_commit=off -c full_page_writes=off"
    echo "$opts" >"$dir/options"
    port=$(free_port)
    echo "$port" >"$dir/port"
    start_server "$dir" "$port" || { cat "$dir/server.log" >&2; exit 1; }
    if [ -n "$owner" ]; then
      # The watchdog: gone with the owner, it takes the server and the folder with it.
      setsid bash -c 'while kill -0 '"$owner"' 2>/dev/null && [ -d "'"$dir"'/data" ]; do sleep 1; done
        "'"$0"'" stop "'"$dir"'"' </dev/null >/dev/null 2>&1 &
    fi
    echo "$port"
    ;;
  standby)
    primary=${3:?standby needs the primary folder}; owner=${4:-}
    mkdir -p "$dir"
    chmod 0755 "$dir"
    [ "$(id -u)" -eq 0 ] && chown "$run_user" "$dir"
    cp "$primary/password" "$dir/password"
    cp "$primary/options" "$dir/options"
    pport=$(cat "$primary/port")
    # Every commit waits for this standby (no reported commit is lost in a failover).
    PGPASSWORD=$(cat "$primary/password") psql -X -q "postgresql://vigiltest@127.0.0.1:$pport/postgres" \
      -c "ALTER SYSTEM SET synchronous_standby_names = '*'" -c "SELECT pg_reload_conf()" >/dev/null
    as_user env PGPASSWORD="$(cat "$primary/password")" "$pg_bin/pg_basebackup" -h 127.0.0.1 -p "$pport" \
      -U vigiltest -D "$dir/data" -R -X stream -c fast >"$dir/basebackup.log" 2>&1 || { cat "$dir/basebackup.log" >&2; exit 1; }
    sed -i 's/^synchronous_standby_names.*//' "$dir/data/postgresql.auto.conf"
    port=$(free_port)
    echo "$port" >"$dir/port"
    start_server "$dir" "$port" || { cat "$dir/server.log" >&2; exit 1; }
    if [ -n "$owner" ]; then
      setsid bash -c 'while kill -0 '"$owner"' 2>/dev/null && [ -d "'"$dir"'/data" ]; do sleep 1; done
        "'"$0"'" stop "'"$dir"'"' </dev/null >/dev/null 2>&1 &
    fi
    echo "$port"
    ;;
  promote)
    as_user "$pg_bin/pg_ctl" -D "$dir/data" -w -s promote >/dev/null
    ;;
  crash)
    as_user "$pg_bin/pg_ctl" -D "$dir/data" -m immediate -w -s stop >/dev/null
    ;;
  restart)
    start_server "$dir" "$(cat "$dir/port")" || { tail -5 "$dir/server.log" >&2; exit 1; }
    ;;
  stop)
    if [ -f "$dir/data/postmaster.pid" ]; then
      as_user "$pg_bin/pg_ctl" -D "$dir/data" -m immediate -w -s stop >/dev/null 2>&1 || true
    fi
    rm -rf "$dir"
    ;;
  *) echo "usage: $0 start|stop|crash|restart|standby|promote DIR [OWNER_PID] [--durable]" >&2; exit 2 ;;
esac

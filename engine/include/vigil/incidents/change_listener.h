#pragma once
// Live review (issue 15): a connection of its own that LISTENs for the incidents other
// workstations commit to a log on PostgreSQL (NOTIFY vigil_incidents, sent by the server on
// commit). A review screen watches socket() and calls take() when it is readable. A log in
// a file has no such channel: listens() is false.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vigil::incidents {

namespace detail {
class Db;
}

class ChangeListener {
 public:
  // Throws as IncidentStore's constructor does when a server log cannot be reached.
  explicit ChangeListener(const std::string& location);
  ~ChangeListener();
  ChangeListener(const ChangeListener&) = delete;
  ChangeListener& operator=(const ChangeListener&) = delete;

  bool listens() const { return db_ != nullptr; }
  // Readable when something arrived (-1 when not listening). May change after a reconnect.
  int socket() const;
  // The ids of incidents committed since the last call; never waits. A lost connection is
  // re-established and reported as StoreUnreachableError (what was announced meanwhile is
  // gone: the caller reloads; socket() may have changed).
  std::vector<std::int64_t> take();

 private:
  std::unique_ptr<detail::Db> db_;
};

}  // namespace vigil::incidents

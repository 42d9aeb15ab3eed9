#!/usr/bin/env python3
"""The CLI reference (docs/cli-reference.md) made from the programs' own --help, so that the
two cannot drift.

    python3 docs/cli_reference.py VIGIL_CLI VIGIL --write   # regenerate the file
    python3 docs/cli_reference.py VIGIL_CLI VIGIL --check   # exit 1 naming what differs

--check also requires every command of `vigil-cli --help` in the man page
packaging/man/vigil-cli.1, and every option of `vigil --help` in packaging/man/vigil.1.
Standard library only."""
import difflib
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
REFERENCE = ROOT / "docs" / "cli-reference.md"


def help_of(program, *args):
    env = dict(os.environ, LANG="C.UTF-8", LC_ALL="C.UTF-8", QT_QPA_PLATFORM="offscreen")
    p = subprocess.run([program, *args, "--help"], capture_output=True, text=True, env=env, timeout=60)
    if p.returncode != 0:
        sys.exit(f"{program} {' '.join(args)} --help: exit {p.returncode}: {p.stderr.strip()}")
    # The usage line names the program as it was started: a build path or /usr/bin.
    text = p.stdout.replace(str(program), pathlib.Path(program).name)
    return "\n".join(line.rstrip() for line in text.strip("\n").splitlines())


def commands_of(top_help):
    # CLI11 lists subcommands under "Subcommands:" as "  name   description", then a blank line.
    parts = re.split(r"^Subcommands:$", top_help, maxsplit=1, flags=re.M | re.I)
    if len(parts) < 2:
        return []
    names = []
    for line in parts[1].splitlines()[1:] if parts[1].startswith("\n") else parts[1].splitlines():
        m = re.match(r"^  (\S+)\s", line)
        if not m:
            break
        names.append(m.group(1))
    return names


def reference(cli, gui):
    top = help_of(cli)
    commands = commands_of(top)
    if not commands:
        sys.exit(f"{cli} --help lists no commands")
    out = ["# CLI reference", "",
           "Made from the programs' own `--help` by `docs/cli_reference.py`; the CTest test",
           "`packaging/cli_reference` fails when this file and the programs differ. Regenerate it with",
           "`python3 docs/cli_reference.py build/release/app/vigil-cli build/release/app/gui/vigil --write`.",
           "", "Exit codes: 0 success, 2 bad input (one line on standard error), 1 internal error.",
           "", "## vigil", "", "```text", help_of(gui, "--lang", "en"), "```", "",
           "## vigil-cli", "", "```text", top, "```", ""]
    def add(path):  # a command's help, then its own subcommands' (incidents users add ...)
        sub = help_of(cli, *path)
        out.extend(["#" * min(len(path) + 2, 6) + " vigil-cli " + " ".join(path), "", "```text", sub, "```", ""])
        for nested in commands_of(sub):
            add(path + [nested])

    for name in commands:
        add([name])
    return "\n".join(out), commands, help_of(gui, "--lang", "en")


def man_problems(commands, gui_help):
    problems = []
    cli_man = (ROOT / "packaging" / "man" / "vigil-cli.1").read_text().replace(r"\-", "-")
    for name in commands:
        if not re.search(r"^\.(B|BR|TP)\s.*(?<![\w-])" + re.escape(name) + r"(?![\w-])", cli_man, re.M):
            problems.append(f"packaging/man/vigil-cli.1 does not describe the command {name}")
    gui_man = (ROOT / "packaging" / "man" / "vigil.1").read_text().replace(r"\-", "-")
    for option in sorted(set(re.findall(r"--[a-z][a-z-]+", gui_help)) - {"--help-all"}):
        if not re.search(re.escape(option) + r"(?![\w-])", gui_man):
            problems.append(f"packaging/man/vigil.1 does not describe the option {option}")
    return problems


def main():
    if len(sys.argv) != 4 or sys.argv[3] not in ("--write", "--check"):
        sys.exit(__doc__)
    text, commands, gui_help = reference(sys.argv[1], sys.argv[2])
    if sys.argv[3] == "--write":
        REFERENCE.write_text(text + "\n")
        print(f"wrote {REFERENCE.relative_to(ROOT)}: {len(commands)} commands")
        return
    problems = man_problems(commands, gui_help)
    current = REFERENCE.read_text() if REFERENCE.exists() else ""
    if current != text + "\n":
        diff = difflib.unified_diff(current.splitlines(), text.splitlines(), "docs/cli-reference.md",
                                    "--help now", lineterm="", n=1)
        print("\n".join(list(diff)[:60]))
        problems.append("docs/cli-reference.md differs from the programs' --help: regenerate it "
                        "with docs/cli_reference.py ... --write")
    for p in problems:
        print(p)
    print(f"cli reference: {len(commands)} commands, {len(problems)} problems")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()

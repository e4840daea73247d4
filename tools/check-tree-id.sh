#!/bin/sh
# check-tree-id.sh - one id for what is in the working tree now (commit, changes, untracked files), so make check-full can tell that make check already passed on it.
#
# Prints a SHA-1 of: HEAD, `git diff HEAD` (staged and unstaged changes to tracked files), and
# the name and blob id of every untracked file that .gitignore does not exclude (build/ is
# excluded).  Writes nothing into the repository.  Outside a git work tree it prints nothing,
# and an empty id never matches.
set -eu
cd "$(dirname "$0")/.."
git rev-parse --is-inside-work-tree > /dev/null 2>&1 || exit 0
{
    git rev-parse HEAD
    git diff HEAD --binary
    git ls-files --others --exclude-standard -z | xargs -0 -r git hash-object --
    git ls-files --others --exclude-standard
} | sha1sum | cut -d' ' -f1

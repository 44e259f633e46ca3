#!/usr/bin/env bash
# Runs docs/design.md's "Your own helicopter" walkthrough verbatim: every line of the ```sh
# blocks between <!-- walkthrough:begin --> and <!-- walkthrough:end -->, in order, in one
# shell from the repository's root, stopping at the first command that fails.
set -euo pipefail
cd "$(dirname "$0")/.."
script=$(awk '
  /<!-- walkthrough:begin -->/ { on = 1; next }
  /<!-- walkthrough:end -->/   { on = 0 }
  on && /^```sh$/              { block = 1; next }
  on && block && /^```$/       { block = 0; next }
  on && block                  { print }
' docs/design.md)
if [ -z "$script" ]; then
  echo "walkthrough.sh: no sh block between the walkthrough markers in docs/design.md" >&2
  exit 1
fi
printf '%s\n' "$script" | bash -euxo pipefail
echo "walkthrough.sh: the walkthrough ran to the end"

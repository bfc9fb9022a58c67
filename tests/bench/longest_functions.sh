#!/usr/bin/env bash
# The N longest function definitions (default 10) in the project's sources, by line count, from
# Universal Ctags' end fields:   bash tests/bench/longest_functions.sh [N]
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-10}
git ls-files '*.cpp' '*.h' | grep -v '^tests/' |
  ctags -L - --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat='%{end} %{line} %{input} %{name}' |
  awk '$1 != "" { printf "%5d  %s:%d  %s\n", $1 - $2 + 1, $3, $2, $4 }' | sort -rn | head -n "$n"

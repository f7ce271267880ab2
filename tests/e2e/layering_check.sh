#!/usr/bin/env bash
# prismesh e2e — plugins include core/ and their own folder only: what two stages share lives in
# core/ (core/layers/ for the layer machinery), so no plugin depends on another's internals.
# usage: layering_check.sh SOURCE_DIR
set -euo pipefail
cd "$1"
bad=0
while IFS= read -r f; do
  own=$(echo "$f" | cut -d/ -f2)
  while IFS= read -r other; do
    if [ "$other" != "$own" ]; then
      echo "$f includes plugins/$other/"
      bad=1
    fi
  done < <(grep -o '#include "plugins/[a-z_0-9]*/' "$f" | cut -d/ -f2)
done < <(find plugins -name '*.cpp' -o -name '*.h' | sort)
grep -rl "#include \"plugins/" core && { echo "core/ includes a plugin"; bad=1; }
exit $bad

#!/usr/bin/env bash
# prismesh e2e — the C++ sources match the repository's .clang-format (Google, 100 columns).
# usage: format_check.sh CLANG_FORMAT SOURCE_DIR
set -euo pipefail
clang_format=$1 source=$2
cd "$source"
find apps core plugins tests -name '*.cpp' -o -name '*.h' | sort \
  | xargs "$clang_format" --dry-run -Werror

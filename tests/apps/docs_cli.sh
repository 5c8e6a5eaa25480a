# docs/cli.md documents, in each program's own section, every flag its --help lists (and
# `tsdtransport merge`'s in tsdtransport's).
# Usage: docs_cli.sh DOCS_CLI_MD TSDPLAN TSDSIM TSDTRAIN TSDTRANSPORT
DOC=$1; shift
. "$(dirname "$0")/cli_lib.sh"
documented() { grep -qE -- "\`$1([ \`=]|\\\\\\|)" "$T/section"; }
for prog in "$@" "$4 merge"; do
  name=$(basename "${prog%% *}")
  awk -v h="## \`$name" 'index($0, h) == 1 { f = 1; print; next } /^## / { f = 0 } f' "$DOC" >"$T/section"
  check "docs/cli.md has a section for $name" test -s "$T/section"
  $prog --help >"$T/help" 2>&1
  # The options' own names: each option line starts with them.
  for flag in $(grep -oE -- '^ +(-[a-z],)?--[a-z][a-z0-9-]*' "$T/help" | sed 's/.*--/--/' | sort -u); do
    case $flag in --help | --version) continue ;; esac
    check "$name${prog#*$name}: $flag is in its section of docs/cli.md" documented "$flag"
  done
done
finish

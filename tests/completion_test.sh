#!/usr/bin/env bash
# CTest `manual_and_completion`: the generated manual page (texfilter.1) renders without a
# warning from man(1) and names every command and every long option the program takes; the bash
# completion completes commands, options, filter modes (also after a comma) and scene files.
#   tests/completion_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
exe=$build/texfilter
fail() { echo "manual_and_completion: $*" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/texfilter-completion.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

"$exe" man-page -o "$tmp/texfilter.1"
warnings=$(MANWIDTH=100 man --warnings=all -l "$tmp/texfilter.1" 2>&1 >/dev/null || true)
[[ -z $warnings ]] || fail "man warns: $warnings"
page=$(MANWIDTH=200 man -l "$tmp/texfilter.1" 2>/dev/null)
for command in render compare check watch view mips bench-build bench sat sat-accuracy schema devices; do
  grep -q "^COMMAND: $command\$" <<<"$page" || fail "the manual page has no section for $command"
  # Every long option of the command, as its own --help lists it, is in the page.
  for option in $("$exe" help "$command" | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
    [[ $option == --help ]] && continue
    grep -qF -- "$option" <<<"$page" || fail "the manual page lacks $command's $option"
  done
done
grep -q "EXIT STATUS" <<<"$page" || fail "no EXIT STATUS"

"$exe" completion -o "$tmp/completion.bash"
# shellcheck disable=SC1091
source "$tmp/completion.bash"
complete_line() {  # the completions of the last word of "$@"
  COMP_WORDS=("$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _texfilter
  printf '%s\n' "${COMPREPLY[@]}"
}
expect() {  # expect WORD LINE...: WORD is among the completions of LINE
  local want=$1
  shift
  complete_line "$@" | grep -qxF -- "$want" || fail "'$*' does not complete to '$want' (got: $(complete_line "$@" | tr '\n' ' '))"
}
cd "$tmp"
mkdir scenes
touch scenes/plane.json scenes/notes.txt
expect render texfilter ren
expect bench texfilter ben
expect --golden texfilter check --gol
expect --junit texfilter check x.json --jun
expect --verbose texfilter render --verb
expect hw-trilinear texfilter render x.json --filter hw-tri
expect nearest,hw-aniso-16 texfilter render x.json --filter nearest,hw-aniso
expect scenes/ texfilter render sce
expect scenes/plane.json texfilter render scenes/
! complete_line texfilter render scenes/ | grep -q notes.txt || fail "offers a file that is not a scene"
expect check texfilter help ch
[[ -z $(complete_line texfilter render --size '') ]] || fail "offers something for --size's value"
echo "manual_and_completion: the manual page and the completion hold"

#!/usr/bin/env bash
# The README's tour as a user runs it: every `$ adem ...` line of an indented block of README.md (and then of the
# docs/*.md pages, whose blocks follow the same convention) is run, in order, in one empty folder, and its printed
# lines (stdout and stderr) are compared with the lines the page shows under it. A shown line "..." stands for any
# number of lines; the lines between two "..." must appear in that order, one after another. What differs from run to run is masked on both sides before the comparison: wall and
# analysis times, the validation's case count and time, the sweep's per-case progress lines (their order depends
# on which of the parallel cases ends first) and its wall-time column. A block whose shown output has an
# "adem: error:" line expects a non-zero exit, every other one exit 0.
# Left out, with the reason printed: the hours-long runs (`figure all` without --quick at the paper's sizes),
# `figure all --quick` (5 minutes; the figure test runs its plans) and `bench` (its table elides columns; tests/bench
# runs it).
# Usage: test_readme_tour.sh path/to/adem SOURCE_DIR (the README's commands name files of the source tree, e.g.
# validation/plans/smoke.toml, as run from its top folder)
set -u
adem="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
source_dir="$(cd "$2" && pwd)"
readme="$source_dir/README.md"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0; passed=0; skipped=0

# The blocks: "CMD<TAB>command" then "OUT<TAB>line" for each shown line, "END" after each command.
awk '
  FNR == 1 { flush() }
  function flush() { if (cmd != "") { print "CMD\t" cmd; for (k = 1; k <= n; ++k) print "OUT\t" out[k]; print "END" }
                     cmd = ""; n = 0 }
  /^    \$ adem / { flush(); c = substr($0, 7); sub(/[ ]+#.*$/, "", c); cmd = c; next }
  /^    / && cmd != "" { out[++n] = substr($0, 5); next }
  { flush() }
  END { flush() }
' "$readme" "$source_dir"/docs/*.md > "$work/blocks"

mask() {
  sed -E -e 's/wall [0-9.]+ s/wall <t> s/' \
         -e 's/(analysis time +)[0-9.e+-]+ s/\1<t> s/' \
         -e 's/\(([0-9]+) cases, [0-9.]+ s\)/(\1 cases, <t> s)/' \
         -e 's/^\[[0-9]+\/[0-9]+\] case .*$/<case progress>/' \
         -e 's/^([0-9]{4}  .*[^ ]) +[0-9.]+$/\1 <wall>/' \
         -e 's/^adem: progress: .*$/<progress>/' \
         -e 's/[[:space:]]+$//'
}

# match EXPECTED ACTUAL: the shown lines, split at "...", found in order (the first segment at the top unless the
# shown output starts with "...").
match() {
  awk -v expected="$1" '
    BEGIN { ns = 1; while ((getline l < expected) > 0) { if (l == "...") { ++ns; anchored[ns] = 0; continue }
                                                          seg[ns, ++len[ns]] = l } anchored[1] = 1 }
    { act[++na] = $0 }
    END {
      pos = 1
      for (s = 1; s <= ns; ++s) {
        if (len[s] == 0) continue
        found = 0
        for (start = pos; start + len[s] - 1 <= na; ++start) {
          ok = 1
          for (k = 1; k <= len[s]; ++k) if (act[start + k - 1] != seg[s, k]) { ok = 0; break }
          if (ok) { found = 1; break }
          if (s == 1 && anchored[1]) break
        }
        if (!found) { print "  missing from the output: " seg[s, 1] (len[s] > 1 ? " (and " len[s] - 1 " more lines)" : ""); exit 1 }
        pos = start + len[s]
      }
    }' "$2"
}

run_block() {  # run_block "command" expected-file
  local cmd="$1" expected="$2"
  case "$cmd" in
    "adem figure all --min-ad"* | "adem figure all --out"*) echo "skip (hours at the paper's sizes): $cmd"; skipped=$((skipped+1)); return ;;
    "adem figure all --quick"*) echo "skip (5 minutes; tests/cli/test_figure.sh runs the figure plans): $cmd"; skipped=$((skipped+1)); return ;;
    "adem bench"*) echo "skip (the README's table elides columns; tests/bench runs it): $cmd"; skipped=$((skipped+1)); return ;;
    "adem validate --quick"*) ;;
    "adem validate"*) echo "skip (the full validation takes most of an hour): $cmd"; skipped=$((skipped+1)); return ;;
  esac
  local args=${cmd#adem }
  # shellcheck disable=SC2086  # the README's words, split as a shell would
  (cd "$work/tour" && "$adem" $args) >"$work/actual.raw" 2>&1
  local rc=$?
  mask <"$work/actual.raw" >"$work/actual"
  mask <"$expected" >"$work/expected.masked"
  local want_error=0
  grep -q '^adem: error:' "$expected" && want_error=1
  if [ "$want_error" -eq 1 ] && [ "$rc" -eq 0 ] || [ "$want_error" -eq 0 ] && [ "$rc" -ne 0 ]; then
    echo "FAIL (exit $rc): $cmd"; sed 's/^/  | /' "$work/actual.raw" | head -5; fail=$((fail+1)); return
  fi
  if ! match "$work/expected.masked" "$work/actual"; then
    echo "FAIL (output differs from the README): $cmd"; sed 's/^/  | /' "$work/actual.raw" | head -40
    fail=$((fail+1)); return
  fi
  passed=$((passed+1))
}

mkdir -p "$work/tour"
ln -s "$source_dir/validation" "$work/tour/validation"
cmd=""
while IFS= read -r line; do
  case "$line" in
    CMD$'\t'*) cmd="${line#CMD$'\t'}"; : >"$work/expected" ;;
    OUT$'\t'*) printf '%s\n' "${line#OUT$'\t'}" >>"$work/expected" ;;
    END) run_block "$cmd" "$work/expected" ;;
  esac
done <"$work/blocks"

echo "$passed passed, $fail failed, $skipped left out"
[ "$passed" -gt 0 ] && [ "$fail" -eq 0 ]

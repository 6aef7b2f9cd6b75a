#!/usr/bin/env bash
# The layers of adem (README, "Architecture"): which folder may include which. A file may include its own folder
# and the folders listed for it; anything else — an upward include, or one that would close a cycle — fails.
# The table itself is checked to be acyclic. Usage: scripts/check-layers.sh [SOURCE_DIR]
set -u
root="${1:-$(dirname "$0")/..}"
cd "$root" || exit 2

# folder: the folders below it (its own is implied). Listed bottom-up.
layers=(
  "dem/common:"
  "dem/contact:dem/common"
  "dem/core:dem/common dem/contact"
  "dem/twobody:dem/common dem/contact dem/core"
  "dem/io:dem/common dem/contact dem/core"
  "dem/scene:dem/common dem/contact dem/core dem/io"
  "equilibrium:dem/common dem/contact dem/core dem/twobody dem/io"
  "analysis:dem/common dem/contact dem/core dem/io dem/scene"
  "workflow:dem/common dem/contact dem/core dem/io dem/scene analysis"
  "validation:dem/common dem/contact dem/core dem/twobody dem/io dem/scene equilibrium analysis workflow"
  "figures:dem/common dem/contact dem/core dem/twobody dem/io dem/scene equilibrium analysis workflow"
  "bench:dem/common dem/contact dem/core dem/twobody dem/io dem/scene equilibrium analysis workflow validation"
  "apps:dem/common dem/contact dem/core dem/twobody dem/io dem/scene equilibrium analysis workflow validation figures bench"
)
declare -A below
order=()
for entry in "${layers[@]}"; do
  folder="${entry%%:*}"
  below[$folder]="${entry#*:}"
  order+=("$folder")
done

fail=0
# The table is bottom-up: every folder a layer may include is listed before it (so no cycle is possible).
seen=" "
for folder in "${order[@]}"; do
  for dep in ${below[$folder]}; do
    case "$seen" in *" $dep "*) ;; *) echo "layer table: $folder lists $dep, which is not below it"; fail=1 ;; esac
  done
  seen="$seen$folder "
done

# The folder (layer) of a path: dem/<sub> inside dem, else the top-level folder.
layer_of() {
  case "$1" in
    dem/*) local rest="${1#dem/}"; echo "dem/${rest%%/*}" ;;
    */*) echo "${1%%/*}" ;;
    *) echo "" ;;
  esac
}

checked=0
while IFS= read -r file; do
  from=$(layer_of "$file")
  [ -n "${below[$from]+x}" ] || { echo "$file: folder $from is not in the layer table"; fail=1; continue; }
  while IFS= read -r inc; do
    to=$(layer_of "$inc")
    [ -z "$to" ] && continue                 # a file of the same folder by its bare name, or a generated header
    [ -n "${below[$to]+x}" ] || continue    # not a project folder (a system or library header)
    [ "$to" = "$from" ] && continue
    case " ${below[$from]} " in
      *" $to "*) ;;
      *) echo "$file includes $inc: $from may not include $to"; fail=1 ;;
    esac
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
  checked=$((checked + 1))
done < <(find dem equilibrium analysis workflow validation figures bench apps -name '*.hpp' -o -name '*.cpp' 2>/dev/null | sort)

if [ "$fail" -ne 0 ]; then echo "0 passed, 1 failed ($checked files)"; exit 1; fi
echo "1 passed, 0 failed ($checked files, ${#order[@]} layers)"

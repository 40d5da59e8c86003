#!/usr/bin/env bash
# Refreshes the committed results/: runs the main job (scripts/run_main.sh, which writes only under out/, or
# OUT=DIR) and copies the summaries and figures it wrote into results/ (RESULTS=DIR to change): MAIN.md as
# main/SUMMARY.md, main_*.md and main_*.png into main/, the other .md and .png files (the classical planners'
# benchmarks, the projected geb079) into foundation/. The main job's sizes (GEB_PAIRS, PAPER_MAPS, FAMILY_MAPS)
# pass through, and SUMMARY.md's "Made by" line names them; the committed results use the defaults. Lists every
# file it copied.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export OUT=${OUT:-$root/out}
results=${RESULTS:-$root/results}
started=$(date +%s.%N)
bash "$root/scripts/run_main.sh"

mkdir -p "$results/foundation" "$results/main"
copied=()
while read -r f; do
  name=$(basename "$f")
  case "$name" in
    MAIN.md) to=$results/main/SUMMARY.md ;;
    main_*) to=$results/main/$name ;;
    *) to=$results/foundation/$name ;;
  esac
  cp "$f" "$to"
  copied+=("${to#"$root"/}")
done < <(find "$OUT" -maxdepth 1 -type f \( -name '*.md' -o -name '*.png' \) -newermt "@$started" | LC_ALL=C sort)
echo
echo "refresh_results copied ${#copied[@]} files from ${OUT#"$root"/}/ into results:"
printf '  %s\n' "${copied[@]}"

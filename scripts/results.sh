#!/usr/bin/env bash
# Regenerates the engine results in docs/RESULTS.md: the synthetic default (ICL-NUIM lr2 camera
# path, Kinect noise model) at 320x240 / 256^3 with rates 1 and 2, ref and fast schedules, all frames
# unless FRAMES is set; then hlsfusion bench (ref vs fast: the four configurations of issue 4 and
# five of issue 11 that load the kernels as real rooms do) and the hw schedule's kernels --accuracy
# / --end-to-end. Takes ~35 minutes on a 2-core machine.
# PARTS (default "runs bench hw fpga") picks what is recomputed (fpga: scripts/fpga_results.sh); a part left out keeps its last
# outputs in out/results, or, where those are missing, the tables docs/RESULTS.md already shows
# (e.g. PARTS="runs bench" after a change that cannot move the hw schedule's figures); the runs
# cannot be taken from docs/RESULTS.md, so a checkout without out/results must include them.
set -euo pipefail
cd "$(dirname "$0")/.."
FRAMES=${FRAMES:-880}
PARTS=${PARTS:-runs bench hw fpga}
BIN=build/bin/hlsfusion
[ -x "$BIN" ] || scripts/build.sh
OUT=out/results
mkdir -p "$OUT"
part() { case " $PARTS " in *" $1 "*) return 0 ;; esac; return 1; }
# The first markdown table after the line of docs/RESULTS.md holding $1 (a part kept from there).
kept_table() { awk -v start="$1" 'index($0, start) { f = 1; next } f && /^\|/ { print; t = 1; next } t { exit }' docs/RESULTS.md; }
if ! part runs && [ ! -f "$OUT/synthetic_fast_rate1/summary.json" ]; then
  echo "results: PARTS=\"$PARTS\" keeps the runs, but $OUT holds none yet: add runs to PARTS once" >&2
  exit 1
fi
runs=()
for schedule in ref fast; do
  for rate in 2 1; do
    dir="$OUT/synthetic_${schedule}_rate$rate"
    runs+=("$dir")
    part runs || continue
    echo "results: $schedule, rate $rate, $FRAMES frames -> $dir" >&2
    "$BIN" run --synthetic --frames "$FRAMES" --schedule "$schedule" --tracking-rate "$rate" \
      --integration-rate "$rate" --out "$dir" --quiet > "$dir.log"
  done
done
# ref vs fast on the same frames, one process per configuration: issue 4's four (the synthetic
# default at both rates, 640x480, 512^3), then issue 11's, which load the kernels as real rooms
# do: denser voxels over the same room (a 4.8 m volume, 18.75 mm voxels), views across a larger
# room with the 4 m far plane used, a wall faced from about a metre, a wall at grazing incidence,
# and views across the larger room with denser voxels. Each line: flags|target median [ms].
BENCH_FRAMES=${BENCH_FRAMES:-100}
bench_cfgs=("--ratio 2 --volume-resolution 256 --tracking-rate 1 --integration-rate 1|12"
            "--ratio 2 --volume-resolution 256 --tracking-rate 2 --integration-rate 2|-"
            "--ratio 1 --volume-resolution 256 --tracking-rate 1 --integration-rate 1|33"
            "--ratio 2 --volume-resolution 512 --tracking-rate 1 --integration-rate 1|33"
            "--ratio 2 --volume-resolution 256 --tracking-rate 1 --integration-rate 1 --volume-size 4.8 --init-pose 0.5,0.5,0.16|12"
            "--ratio 2 --volume-resolution 256 --tracking-rate 1 --integration-rate 1 --scene office --path across|12"
            "--ratio 2 --volume-resolution 256 --tracking-rate 1 --integration-rate 1 --scene office --path closeup|12"
            "--ratio 2 --volume-resolution 256 --tracking-rate 1 --integration-rate 1 --path grazing|12"
            "--ratio 2 --volume-resolution 256 --tracking-rate 1 --integration-rate 1 --scene office --path across --volume-size 4.8 --init-pose 0.5,0.5,0.1|12")
bench_out="$OUT/bench.txt"
if part bench; then
  : > "$bench_out"
  i=0
  for line in "${bench_cfgs[@]}"; do
    cfg=${line%|*}
    echo "results: bench $cfg" >&2
    { echo "\$ build/bin/hlsfusion bench --synthetic --frames $BENCH_FRAMES $cfg"
      # shellcheck disable=SC2086
      "$BIN" bench --synthetic --frames "$BENCH_FRAMES" $cfg --json "docs/bench_$i.json" 2>/dev/null
      echo; } >> "$bench_out"
    i=$((i + 1))
  done
fi
targets=$(mktemp)
for line in "${bench_cfgs[@]}"; do echo "${line##*|}"; done > "$targets"

# bench.txt as one markdown row per configuration: flags, ref and fast medians, speedup, fast
# p90, p90 / median and FPS, peak RSS, and the target (issue 11) met or missed by how much.
bench_summary() {
  echo "| configuration | ref median [ms] | fast median [ms] | speedup | fast p90 [ms] | p90 / median | fast FPS | fast peak RSS [MiB] | target [ms] | target |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"
  awk -v tf="$targets" '/^\$ / { sub(/^.*--frames [0-9]+ /, ""); cfg = $0; getline target < tf }
       /^frame / { ref = $2; fast = $4; p90 = $5; speedup = $6 }
       /^fast: / { fps = $8; rss = $12
                   if (target == "-") verdict = "-"
                   else if (fast <= target && p90 <= 1.5 * fast) verdict = "met"
                   else if (fast <= target) verdict = sprintf("median met; p90 %.2fx the median", p90 / fast)
                   else verdict = sprintf("missed by %.1f ms (%.0f %%)", fast - target, 100 * (fast - target) / target)
                   printf "| `%s` | %s | %s | %s | %s | %.2f | %s | %s | %s | %s |\n", cfg, ref, fast, speedup, p90,
                          p90 / fast, fps, rss, target, verdict }' "$1"
}

# The hw schedule (HLS designs, C-simulated): table 4.1 beside ours, and the SLAM loop with each
# hw kernel swapped in (issue 3).
HW_ACC_ARGS="--synthetic --frames 880 --samples 8"
HW_E2E_ARGS="--synthetic --frames 200"
if part hw; then
  echo "results: kernels --accuracy $HW_ACC_ARGS" >&2
  # shellcheck disable=SC2086
  "$BIN" kernels --accuracy $HW_ACC_ARGS --json docs/hw_accuracy.json --markdown "$OUT/hw_accuracy.md" \
    > "$OUT/hw_accuracy.txt" 2>/dev/null
  echo "results: kernels --end-to-end $HW_E2E_ARGS" >&2
  # shellcheck disable=SC2086
  "$BIN" kernels --end-to-end $HW_E2E_ARGS --json docs/hw_end_to_end.json --markdown "$OUT/hw_end_to_end.md" \
    > "$OUT/hw_end_to_end.txt" 2>/dev/null
else
  [ -s "$OUT/hw_accuracy.md" ] || kept_table "Command: \`build/bin/hlsfusion kernels --accuracy" > "$OUT/hw_accuracy.md"
  [ -s "$OUT/hw_accuracy.txt" ] || grep "raycast normals" docs/RESULTS.md > "$OUT/hw_accuracy.txt" || true
  [ -s "$OUT/hw_end_to_end.md" ] || kept_table "Command: \`build/bin/hlsfusion kernels --end-to-end" > "$OUT/hw_end_to_end.md"
fi

mkdir -p docs/images
for f in render_final render_birdseye trajectory_top; do
  cp "$OUT/synthetic_fast_rate1/$f.png" "docs/images/synthetic_rate1_$f.png"
done
{
  echo "<!-- generated by scripts/results.sh ($(date -u +%Y-%m-%d), FRAMES=$FRAMES, PARTS=$PARTS); do not edit by hand -->"
  echo "# Engine results"
  echo
  echo "Synthetic default sequence (docs/synthetic.md): the ICL-NUIM living-room-2 camera path, 640x480"
  echo "depth with the Kinect v1 noise model, ratio 2 (320x240), 256^3 voxels over 8 m, every kernel on"
  echo "the schedule in the run's name (ref: single-threaded oracle; fast: 2 OpenMP threads), on this"
  echo "repository's 2-core CI-class machine. FPS counts pipeline time only (not rendering the input)."
  echo
  echo "Command: \`scripts/results.sh\` (each row: \`build/bin/hlsfusion run --synthetic --frames $FRAMES"
  echo "--schedule S --tracking-rate R --integration-rate R --out DIR\`, then \`build/bin/hlsfusion table DIR...\`)."
  echo
  "$BIN" table "${runs[@]}"
  echo
  echo "Mean time per frame of each kernel [ms], averaged over all frames of each run"
  echo "(\`build/bin/hlsfusion table --kernels DIR...\`):"
  echo
  "$BIN" table --kernels "${runs[@]}"
  echo
  echo "## ref vs fast (\`hlsfusion bench\`)"
  echo
  echo "Both schedules on the same $BENCH_FRAMES frames in one process (frames preloaded; median and p90 per"
  echo "frame; speedup = ref median / fast median; with fast, reduce is fused into track). JSON: docs/bench_N.json."
  echo "Targets (issue 11, two cores, tracking and integration every frame): 12 ms at 320x240 / 256^3 on the"
  echo "synthetic default and on the configurations that load the kernels as real rooms do (the last five),"
  echo "33 ms at 640x480 (\`--ratio 1\`) and at 512^3, and p90 at most 1.5 x the median everywhere. The machine"
  echo "is shared with other jobs: medians move by 10-30 % between runs, ratios in one run much less."
  echo
  bench_summary "$bench_out"
  echo
  echo '```'
  cat "$bench_out"
  echo '```'
  echo
  echo "## hw schedule: the HLS designs, C-simulated (docs/hw.md)"
  echo
  echo "Synthesis was not run here: \"hw model\" is our cost model (cycles from each design's trip"
  echo "counts, II and processing elements at 10 ns, with the C-simulation's counts for the data-dependent"
  echo "kernels), beside the thesis's HLS estimate for the same work (track and reduce scaled to the ICP"
  echo "passes run, docs/hw.md). Errors: mean relative error against ref over elements valid in ref, each"
  echo "kernel given ref's own inputs (errors do not compound), on frames of a fast run over the sequence;"
  echo "integrate compares the voxels one call updates, raycast the vertex map (normals below the table)."
  echo "ref CPU / hw C-sim: ms per call on this machine (C-simulation time, not FPGA time)."
  echo
  echo "Command: \`build/bin/hlsfusion kernels --accuracy $HW_ACC_ARGS --json docs/hw_accuracy.json\`"
  echo
  cat "$OUT/hw_accuracy.md"
  echo
  echo '```'
  grep "raycast normals" "$OUT/hw_accuracy.txt" || true
  echo '```'
  echo
  echo "Inside the SLAM loop: every kernel ref except the one in hw (\"all\": every kernel with a hw design"
  echo "in hw), same frames, default configuration (320x240, 256^3, rates 2/2); ATE against ground truth,"
  echo "reconstruction error of the final mesh against the synthetic scene; ms/frame is C-simulation time."
  echo
  echo "Command: \`build/bin/hlsfusion kernels --end-to-end $HW_E2E_ARGS --json docs/hw_end_to_end.json\`"
  echo
  cat "$OUT/hw_end_to_end.md"
  echo
  echo "Fast, rate 1 run: the model from the final pose, the floor plan (model seen from above, cut below"
  echo "the highest camera position) and the estimated vs ground-truth path (top view):"
  echo
  echo "![final view](images/synthetic_rate1_render_final.png)"
  echo "![floor plan](images/synthetic_rate1_render_birdseye.png)"
  echo "![trajectory](images/synthetic_rate1_trajectory_top.png)"
} > docs/RESULTS.md
# The same table in the README, between its results markers.
table=$(mktemp)
{
  echo "Synthetic default (ICL-NUIM lr2 camera path, Kinect v1 noise model), 880 frames, 320x240 / 256^3,"
  echo "ref and fast schedules on a 2-core machine; produced by \`scripts/results.sh\` (details and per-kernel times in"
  echo "[docs/RESULTS.md](docs/RESULTS.md)):"
  echo
  "$BIN" table "${runs[@]}"
  echo
  echo "The hw schedule (HLS designs C-simulated bit-accurately; synthesis not run here), each kernel"
  echo "against ref (\`hlsfusion kernels --accuracy $HW_ACC_ARGS\`, thesis table 4.1 beside ours):"
  echo
  cut -d'|' -f1-8 "$OUT/hw_accuracy.md" | sed 's/$/|/'
  echo
  echo "ref vs fast on the same $BENCH_FRAMES frames in one process (\`hlsfusion bench --synthetic --frames $BENCH_FRAMES\`"
  echo "plus the flags in the first column; per-kernel times in docs/RESULTS.md, JSON in docs/bench_N.json):"
  echo
  bench_summary "$bench_out"
  echo
  echo "and inside the SLAM loop, 200 frames (\`hlsfusion kernels --end-to-end $HW_E2E_ARGS\`; \"all\" = every"
  echo "kernel with a hw design in hw):"
  echo
  head -2 "$OUT/hw_end_to_end.md"
  grep '^| all ' "$OUT/hw_end_to_end.md"
  echo
  echo "![floor plan of the reconstruction](docs/images/synthetic_rate1_render_birdseye.png)"
} > "$table"
awk -v tf="$table" '
  /<!-- results:begin/ { print; while ((getline line < tf) > 0) print line; skip = 1; next }
  /<!-- results:end -->/ { skip = 0 }
  !skip { print }' README.md > README.md.new && mv README.md.new README.md
rm -f "$table" "$targets"
echo "results: wrote docs/RESULTS.md and the README table (parts recomputed: $PARTS)" >&2
if part fpga; then scripts/fpga_results.sh; fi
cat docs/RESULTS.md

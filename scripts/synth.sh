#!/usr/bin/env bash
# ppconv — synthesise the Verilog core (rtl/*.v, top ppconv_core) with yosys 0.23 for small
# configurations and print the statistics the README quotes.
#
# Usage: scripts/synth.sh [-o DIR] [-t SECONDS] [CONFIG ...]
#   CONFIG   "PIPELINES TAPS MAX_SIDE MAX_BASE VOXEL_BITS FORMATS TABLE_MODE", one word (quoted, or
#            with commas for the spaces), the arguments of modules/rtl/rtl_params.cpp. Default: the
#            two configurations "2 2 32 64 8 default 0" and "4 3 16 32 8 default 0".
#   -o DIR   work directory (the parameter tool, yosys scripts, logs, netlists); default: a new
#            /tmp/ppconv-synth.XXXXXX, kept so the logs can be read afterwards.
#   -t S     timeout of each yosys run, seconds (default 1800).
#   Environment: YOSYS (default yosys), CXX (default g++), RTL_DIR (default <repo>/rtl).
#
# Per configuration it builds nothing but the parameter tool (once, into DIR), takes its Verilator
# -G list and hands every parameter to yosys (hierarchy -chparam, the form of chparam -set for
# modules read with -defer), then runs three yosys steps, each timed (wall time, yosys' peak memory):
#   1 elaborate  read_verilog -defer -sv; hierarchy -check -top ppconv_core -chparam ... (all of them)
#   2 coarse     proc; opt; wreduce; stat -width (hierarchy kept: per module, design total with
#                instance counts); then on a flattened copy the $mul cells (counted before alumacc
#                merges them into $macc) and, after memory -nomap, the $mem_v2 cells (WIDTH*SIZE)
#   3 synth      synth -top ppconv_core -flatten -run begin:fine (coarse synthesis, memory -nomap),
#                then synth's fine steps without memory_map and without the opt -fast before abc:
#                opt -fast -full; opt -full; techmap; abc -fast; opt -fast; stat; check; ltp -noff
# and prints:
#   - the multipliers: convolution (convolution_group.v / convolution_pipeline.v; expected 3*M*N_P),
#     compositing (rendering_pipelines.v) and elsewhere, with their widths (A x B -> Y, s signed)
#   - memory bits before mapping, per memory kind (memories stay $mem_v2 cells: the delay lines,
#     the weight ROM, the slice tables, the LUT and the register file are not mapped to flip-flops,
#     which the K-delay lines of CAP+2 words would make far larger and slower)
#   - after synthesis: cells, flip-flops, the longest topological path in cells (ltp -noff: FFs and
#     the $mem_v2 cells end paths), latches ($dlatch*, $_DLATCH*), check's problem count (it finds
#     combinational loops; 0 expected) and any loop ltp detected.
# Exit status: 0; 1 if a latch, a check problem or a loop was found; 2 for a usage error; other:
# a step failed (its log is named).
#
# Time (2 cores, yosys 0.23): most of step 1 is yosys evaluating convolution_group's weight ROM
# (its initial block calls the constant function lag_w once per ROM word; yosys 0.23 takes time
# quadratic in the number of calls), about 1 min per convolution_group variant (3 per
# configuration) for M = 2 and longer for M = 3.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rtl=${RTL_DIR:-$here/rtl}
yosys=${YOSYS:-yosys}
cxx=${CXX:-g++}
work=""
limit=1800

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 2; }
while getopts "o:t:h" opt; do
  case $opt in
    o) work=$OPTARG ;;
    t) limit=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ $limit =~ ^[0-9]+$ ]] || { echo "synth.sh: -t wants seconds" >&2; exit 2; }
if [[ $# -eq 0 ]]; then set -- "2 2 32 64 8 default 0" "4 3 16 32 8 default 0"; fi

command -v "$yosys" > /dev/null || { echo "synth.sh: no $yosys" >&2; exit 2; }
command -v "$cxx" > /dev/null || { echo "synth.sh: no $cxx" >&2; exit 2; }
[[ -f $rtl/ppconv_core.v ]] || { echo "synth.sh: no $rtl/ppconv_core.v" >&2; exit 2; }
yver=$("$yosys" -V)
[[ $yver == "Yosys 0.23 "* ]] || echo "synth.sh: warning: written for yosys 0.23, this is $yver" >&2
if [[ -z $work ]]; then work=$(mktemp -d /tmp/ppconv-synth.XXXXXX); fi
mkdir -p "$work"
work=$(cd "$work" && pwd)

# ---- the parameter tool
tool=$work/rtl_params
"$cxx" -std=c++17 -O1 -I"$here" "$here/modules/rtl/rtl_params.cpp" "$here/modules/core_params.cpp" -o "$tool"

# the Verilog sources (ppconv_core.v's includes are found through -I)
sources=()
for f in "$rtl"/*.v; do sources+=("$f"); done
core_params=$(sed -n 's/^ *parameter \(integer \)\{0,1\}\([A-Z_][A-Z0-9_]*\) *=.*/\2/p' "$rtl/ppconv_core.v")

# ---- helpers
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }
peak() { sed -n 's/.*MEM: \([0-9.]*\) MB peak.*/\1/p' "$1" | tail -1; }
# the passes that took most of a yosys run (its -d summary)
toppasses() {
  sed -n '/^\(\[[0-9.]*\] \)\{0,1\}Time spent:/,$p' "$1" | sed 's/^\[[0-9.]*\] //' \
    | awk 'NR > 1 && $3 == "calls" && n < 3 { printf "%s%s %s s", (n ? ", " : ""), $5, $4; n++ }'
}
# run a yosys script with the timeout; on failure name the log and stop
run_yosys() {  # NAME -> $work/cfg/NAME.{ys,log}; sets t_NAME, m_NAME
  local name=$1 t0 t1 rc=0
  t0=$(now)
  timeout "$limit" "$yosys" -q -t -d -l "$cw/$name.log" -s "$cw/$name.ys" > "$cw/$name.out" 2>&1 || rc=$?
  t1=$(now)
  if [[ $rc -ne 0 ]]; then
    echo "synth.sh: yosys step '$name' failed (exit $rc$([[ $rc -eq 124 ]] && echo ", timeout after $limit s")); see $cw/$name.log" >&2
    tail -5 "$cw/$name.out" >&2 || true
    exit 3
  fi
  printf -v "t_$name" '%s' "$(secs "$t0" "$t1")"
  printf -v "m_$name" '%s' "$(peak "$cw/$name.log")"
}
strip() { sed 's/^\[[0-9.]*\] //' "$@"; }  # yosys -t timestamps off

status=0
index=0
for config in "$@"; do
  index=$((index + 1))
  read -r -a args <<< "${config//,/ }"
  if [[ ${#args[@]} -ne 7 ]]; then echo "synth.sh: CONFIG wants 7 fields: '$config'" >&2; exit 2; fi
  cw=$work/config$index
  mkdir -p "$cw"

  # ---- the -G list -> hierarchy -chparam NAME value, every parameter the tool gives
  glist=$("$tool" "${args[@]}")
  chparam=""
  declare -A value=()
  for g in $glist; do
    [[ $g =~ ^-G([A-Za-z_][A-Za-z0-9_]*)=(-?[0-9]+)$ ]] || { echo "synth.sh: unexpected tool output '$g'" >&2; exit 3; }
    name=${BASH_REMATCH[1]}
    grep -qx "$name" <<< "$core_params" || { echo "synth.sh: ppconv_core has no parameter $name" >&2; exit 3; }
    value[$name]=${BASH_REMATCH[2]}
    chparam+=" -chparam $name ${BASH_REMATCH[2]}"
  done
  defaults=""
  for p in $core_params; do [[ -n ${value[$p]+x} ]] || defaults+=" $p"; done
  n_p=${value[N_P]:?} m=${value[M]:?}

  # ---- step 1: elaborate
  {
    echo "read_verilog -defer -sv -I$rtl ${sources[*]}"
    echo "hierarchy -check -top ppconv_core$chparam"
    echo "write_rtlil $cw/elab.il"
  } > "$cw/elaborate.ys"
  # ---- step 2: coarse statistics
  cat > "$cw/coarse.ys" <<EOF
read_rtlil $cw/elab.il
proc
opt
wreduce
tee -q -o $cw/coarse_latches.txt select -count t:\$dlatch t:\$adlatch t:\$dlatchsr
tee -q -o $cw/coarse_hier.stat stat -width
write_rtlil $cw/coarse.il
flatten
select t:\$mul
write_rtlil -selected $cw/muls.il
select -clear
memory -nomap
select t:\$mem_v2 t:\$mem
write_rtlil -selected $cw/mems.il
select -clear
EOF
  # ---- step 3: generic synthesis, memories kept
  cat > "$cw/synth.ys" <<EOF
read_rtlil $cw/coarse.il
synth -top ppconv_core -flatten -run begin:fine
opt -fast -full
opt -full
techmap
abc -fast
opt -fast
hierarchy -check
tee -q -o $cw/final.stat stat
tee -q -o $cw/final_check.txt check
tee -q -o $cw/ltp.txt ltp -noff
tee -q -o $cw/final_latches.txt select -count t:\$dlatch t:\$adlatch t:\$dlatchsr t:\$_DLATCH_* t:\$_DLATCHSR_*
write_rtlil $cw/synth.il
EOF
  echo "== configuration $index: ${args[*]}"
  echo "   parameters: $glist"
  [[ -z $defaults ]] || echo "   ppconv_core defaults kept for:$defaults"
  run_yosys elaborate
  run_yosys coarse
  run_yosys synth

  # ---- multipliers (flattened copy after proc; opt; wreduce: one line per $mul instance)
  grep -v 'parameter .INIT' "$cw/muls.il" | awk '
    /^ *attribute \\src / { src = $3 }
    /^ *cell \$mul / { c = 1; as = "u"; bs = "u"; next }
    c && /parameter \\A_SIGNED/ { if ($3 + 0) as = "s" }
    c && /parameter \\B_SIGNED/ { if ($3 + 0) bs = "s" }
    c && /parameter \\A_WIDTH/ { aw = $3 }
    c && /parameter \\B_WIDTH/ { bw = $3 }
    c && /parameter \\Y_WIDTH/ { yw = $3 }
    c && /^ *end$/ { f = src; gsub(/"/, "", f); sub(/:.*/, "", f); sub(/.*\//, "", f)
                     print f, aw as "x" bw bs "->" yw; c = 0; src = "" }' > "$cw/muls.txt"
  mulgroup() {  # FILE-REGEX -> "N [k x AxB->Y, ...]"
    local sel n
    sel=$(awk -v re="$1" '$1 ~ re { print $2 }' "$cw/muls.txt")
    n=$(grep -c . <<< "$sel" || true)
    if [[ $n -eq 0 ]]; then echo 0; return; fi
    echo "$n [$(sort <<< "$sel" | uniq -c | sort -k1,1nr | awk '{ printf "%s%d x %s", (NR > 1 ? ", " : ""), $1, $2 }')]"
  }
  conv=$(mulgroup '^convolution_(group|pipeline)\.v$')
  comp=$(mulgroup '^rendering_pipelines\.v$')
  others=$(awk '$1 !~ /^(convolution_(group|pipeline)|rendering_pipelines)\.v$/ { print $1 }' "$cw/muls.txt" \
           | sort | uniq -c | awk '{ printf "%s%s %d", (NR > 1 ? ", " : ""), $2, $1 }')
  nmul=$(grep -c . "$cw/muls.txt" || true)
  hmul=$(strip "$cw/coarse_hier.stat" | sed -n '/=== design hierarchy ===/,$p' | awk '$1 ~ /^\$mul(_|$)/ { s += $2 } END { print s + 0 }')
  echo "   multipliers after proc; opt; wreduce (\$mul cells, all instances; A x B -> Y bits, s signed):"
  echo "     convolution (convolution_group, convolution_pipeline): ${conv}  -- expected 3*M*N_P = $((3 * m * n_p))"
  echo "     compositing (rendering_pipelines): ${comp}"
  echo "     elsewhere: ${others:-none}; total $nmul (stat's design total: $hmul)"
  echo "     per module (stat -width, one instance each):"
  strip "$cw/coarse_hier.stat" | awk '
    /^=== design hierarchy ===/ { exit }
    /^=== / { mod = $2; sub(/^\$paramod\$[0-9a-f]*\\/, "", mod); sub(/^\\/, "", mod) }
    $1 ~ /^\$mul(_|$)/ { line[mod] = line[mod] sprintf(" %s x%d", $1, $2) }
    END { for (m in line) printf "       %-24s%s\n", m, line[m] }' | sort | uniq -c \
    | awk '{ c = $1; $1 = ""; printf "%s%s\n", $0, (c > 1 ? "   (" c " parameterisations)" : "") }'

  # ---- memory bits ($mem_v2 after memory -nomap, flattened: one cell per instance)
  grep -v 'parameter .INIT' "$cw/mems.il" | awk '
    /^ *cell \$mem(_v2)? / { c = 1; next }
    c && /parameter \\MEMID/ { id = $3; gsub(/"/, "", id); gsub(/\\/, "", id) }
    c && /parameter \\SIZE/ { size = $3 }
    c && /parameter \\WIDTH/ { width = $3 }
    c && /^ *end$/ {
      k = id
      if (k ~ /rom_q$/) k = "weight ROM (rom_q)"
      else if (k ~ /box_q$/) k = "box weights (box_q)"
      else if (k ~ /j_group\..*\.d[vtsf]\.mem_q$/) k = "j-delay lines"
      else if (k ~ /k_group\..*\.d[vtsf]\.mem_q$/) k = "k-delay lines"
      else if (k ~ /\.l[vtf]\.mem_q$/) k = "left-folding delay lines"
      else if (k ~ /(t0i_q|t0j_q|d_q|a_q)$/) k = "shear slice tables"
      else if (k ~ /lut_[rgba]_q$/) k = "transfer-function LUT"
      else if (k ~ /regs_q$/) k = "register file"
      else { gsub(/\[[0-9]+\]/, "", k) }
      print k "|" size "x" width "|" size * width; c = 0 }' > "$cw/mems.txt"
  membits=$(awk -F'|' '{ s += $3 } END { print s + 0 }' "$cw/mems.txt")
  nmem=$(grep -c . "$cw/mems.txt" || true)
  prebits=$(strip "$cw/coarse_hier.stat" | sed -n '/=== design hierarchy ===/,$p' | awk '/Number of memory bits/ { print $NF; exit }')
  echo "   memory bits before mapping (\$mem_v2 WIDTH*SIZE after memory -nomap): $membits in $nmem memories"
  echo "     (stat before memory_collect: ${prebits:-?}; memories that optimise to constants are gone)"
  sort "$cw/mems.txt" | awk -F'|' '
    { if ($1 != k && NR > 1) flush(); k = $1; n++; bits += $3; if (index(" " shapes " ", " " $2 " ") == 0) shapes = shapes (shapes ? " " : "") $2 }
    END { if (NR) flush() }
    function flush() { printf "     %-26s %3d x %-12s %9d bits\n", k, n, shapes " words x bits", bits; n = 0; bits = 0; shapes = "" }' \
    | sed 's/ words x bits/ (words x bits)/' | sort -k1,1

  # ---- after synthesis
  cells=$(strip "$cw/final.stat" | awk '/Number of cells/ { print $NF; exit }')
  ffs=$(strip "$cw/final.stat" | awk '$1 ~ /^\$_.*DFF/ { s += $2 } END { print s + 0 }')
  memcells=$(strip "$cw/final.stat" | awk '$1 ~ /^\$mem/ { s += $2 } END { print s + 0 }')
  ltp_line=$(strip "$cw/ltp.txt" | grep -m1 'Longest topological path' || true)
  ltp_len=$(sed -n 's/.*length=\([0-9-]*\).*/\1/p' <<< "$ltp_line")
  ltp_from=$(strip "$cw/ltp.txt" | awk '$1 == "0:" { $1 = ""; sub(/^ /, ""); print; exit }')
  ltp_to=$(strip "$cw/ltp.txt" | awk '$1 ~ /^[0-9]+:$/ { l = $0 } END { sub(/^ *[0-9]+: /, "", l); sub(/ \(via .*/, "", l); print l }')
  loops=$(grep -c 'Detected loop' "$cw/synth.log" || true)
  latches=$(strip "$cw/final_latches.txt" | awk '/objects/ { print $1; exit }')
  coarse_latches=$(strip "$cw/coarse_latches.txt" | awk '/objects/ { print $1; exit }')
  problems=$(strip "$cw/final_check.txt" | sed -n 's/.*[Ff]ound and reported \([0-9]*\) problems.*/\1/p' | tail -1)
  coarse_problems=$(strip "$cw/synth.log" | sed -n 's/.*[Ff]ound and reported \([0-9]*\) problems.*/\1/p' | head -1)
  undriven=$(grep -c 'is used but has no driver' "$cw/synth.log" || true)
  echo "   after synthesis (flattened, memories kept as $memcells \$mem_v2 cells, abc -fast): $cells cells, $ffs flip-flops"
  echo "     longest topological path (ltp -noff): ${ltp_len:-?} cells, from ${ltp_from:-?} to ${ltp_to:-?}"
  echo "     latches: ${latches:-?} (after proc: ${coarse_latches:-?})"
  echo "     check: ${problems:-?} problems; combinational loops: $([[ ${problems:-1} -eq 0 && $loops -eq 0 ]] && echo none || echo "see $cw/final_check.txt") (ltp: $loops loops)"
  if [[ ${coarse_problems:-0} -ne 0 ]]; then
    echo "     (synth's own check after flatten, before opt: $coarse_problems problems, $undriven of them undriven wires; see $cw/synth.log)"
  fi
  echo "   time / peak memory: elaborate ${t_elaborate} s / ${m_elaborate} MB ($(toppasses "$cw/elaborate.log")); coarse ${t_coarse} s / ${m_coarse} MB; synth ${t_synth} s / ${m_synth} MB ($(toppasses "$cw/synth.log"))"
  echo "   logs: $cw"
  if [[ ${latches:-1} -ne 0 || ${problems:-1} -ne 0 || $loops -ne 0 ]]; then status=1; fi
  unset value
done
exit $status

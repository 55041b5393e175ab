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
#     and source lines; multipliers with a constant operand (e.g. the weight ROM's address
#     (...) * M when M is not a power of two) are counted apart; and stat's per-module lines
#   - memory bits before mapping, per memory kind, as declared (memory_collect) and as synthesis
#     keeps them (memory -nomap). Memories stay $mem_v2 cells throughout: the delay lines (CAP+2
#     words), the weight ROM, the slice tables, the LUT and the register file are not mapped to
#     flip-flops (memory_map would turn the K-delay lines alone into 10^5 flip-flops and muxes)
#   - after synthesis: cells, flip-flops, the longest topological path in cells (ltp -noff: FFs and
#     the $mem_v2 cells end paths), latches ($dlatch*, $_DLATCH*), check's problem count (it finds
#     combinational loops; 0 expected) and any loop ltp detected
#   - each step's wall time and peak memory, with the passes that took longest
# Exit status: 0; 1 if a latch, a check problem or a loop was found; 2 for a usage error; other:
# a step failed (its log is named).
#
# Time, 2 cores, before the weight ROM became one constant function: "2 2 32 64 8 default 0" about
# 4.5 min (elaborate 2 min, coarse 8 s, synth 2 min, 1.3 GB); "4 3 16 32 8 default 0" about 16 min
# (elaborate 11 min, coarse 18 s, synth 5 min, 3.1 GB). Nearly all of "elaborate" was yosys
# evaluating the ROM's initial block, a constant-function call per ROM word (2 * 2^PHASE_W * M
# words), each costing yosys 0.23 time that grows with the calls already made; convolution_group.v
# now computes the whole ROM in one call (rom_image), which makes elaboration seconds and both
# configurations about 9 min in all (measured on a copy with that change).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rtl=${RTL_DIR:-$here/rtl}
yosys=${YOSYS:-yosys}
cxx=${CXX:-g++}
work=""
limit=1800

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit "$1"; }
while getopts "o:t:h" opt; do
  case $opt in
    o) work=$OPTARG ;;
    t) limit=$OPTARG ;;
    h) usage 0 ;;
    *) usage 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ $limit =~ ^[0-9]+$ ]] || { echo "synth.sh: -t wants seconds" >&2; exit 2; }
if [[ $# -eq 0 ]]; then set -- "2 2 32 64 8 default 0" "4 3 16 32 8 default 0"; fi
for config in "$@"; do
  read -r -a args <<< "${config//,/ }"
  [[ ${#args[@]} -eq 7 ]] || { echo "synth.sh: CONFIG wants 7 fields: '$config'" >&2; exit 2; }
done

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
    | awk 'NR > 1 && $3 == "calls" && n < 3 { printf "%s%s %s s", (n ? ", " : ""), $6, $4; n++ }'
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
untime() { sed -i 's/^\[[0-9.]*\] //' "$@"; }  # yosys -t timestamps off (the small tee'd files)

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
design -save flat
memory_collect
select t:\$mem_v2 t:\$mem
write_rtlil -selected $cw/mems_declared.il
select -clear
design -load flat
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
  untime "$cw"/*.stat "$cw"/*.txt

  # ---- multipliers (a flattened copy after proc; opt; wreduce: one $mul cell per instance; the
  # defining file and line from the cell's name, $flatten\<path>.$mul$<file>:<line>$<n>; a
  # multiplier with a constant operand is counted apart)
  grep -v 'parameter .INIT' "$cw/muls.il" | awk '
    /^ *cell \$mul / { c = 1; as = "u"; bs = "u"; k = "var"; f = $3; sub(/\$[0-9]+$/, "", f); sub(/.*\//, "", f)
                       if (f !~ /\.s?v:[0-9]+$/) f = "?:0"; next }
    c && /parameter \\A_SIGNED/ { if ($3 + 0) as = "s" }
    c && /parameter \\B_SIGNED/ { if ($3 + 0) bs = "s" }
    c && /parameter \\A_WIDTH/ { aw = $3 }
    c && /parameter \\B_WIDTH/ { bw = $3 }
    c && /parameter \\Y_WIDTH/ { yw = $3 }
    c && /^ *connect \\[AB] [0-9]+\047[01xz]+$/ { k = "const" }
    c && /^ *end$/ { split(f, fl, ":"); print fl[1], fl[2], k, aw as "x" bw bs "->" yw; c = 0 }' > "$cw/muls.txt"
  mulgroup() {  # FILE-REGEX var|const -> "N [k x AxB->Y (lines), ...]"
    awk -v re="$1" -v k="$2" '$1 ~ re && $3 == k { print $4, $2 }' "$cw/muls.txt" | sort -k1,1 -k2,2n | awk '
      function flush() { if (w != "") { out[++no] = sprintf("%d x %s (line %s)", c, w, ls); cnt[no] = c } }
      $1 != w { flush(); w = $1; c = 0; ls = ""; last = "" }
      { c++; n++; if ($2 != last) { ls = ls (ls != "" ? "," : "") $2; last = $2 } }
      END { flush(); printf "%d", n
            if (no) { printf " ["; for (i = 1; i <= no; i++) printf "%s%s", (i > 1 ? ", " : ""), out[i]; printf "]" }
            printf "\n" }'
  }
  conv_re='^convolution_(group|pipeline)\.v$'
  comp_re='^rendering_pipelines\.v$'
  conv=$(mulgroup "$conv_re" var)
  conv_k=$(mulgroup "$conv_re" const)
  comp=$(mulgroup "$comp_re" var)
  comp_k=$(mulgroup "$comp_re" const)
  others=$(awk '$1 !~ /^(convolution_(group|pipeline)|rendering_pipelines)\.v$/ { print $1 " " $3 }' "$cw/muls.txt" \
           | sort | uniq -c | awk '{ printf "%s%s %d%s", (NR > 1 ? ", " : ""), $2, $1, ($3 == "const" ? " by a constant" : "") }')
  nmul=$(awk 'END { print NR }' "$cw/muls.txt")
  hier() { sed -n '/=== design hierarchy ===/,$p' "$cw/coarse_hier.stat"; }
  hmul=$(hier | awk '$1 ~ /^\$mul(_|$)/ { s += $2 } END { print s + 0 }')
  echo "   multipliers after proc; opt; wreduce (\$mul cells, all instances; A x B -> Y bits, s signed):"
  echo "     convolution (convolution_group, convolution_pipeline): $conv -- expected 3*M*N_P = $((3 * m * n_p))"
  [[ $conv_k == 0 ]] || echo "       and by a constant: $conv_k"
  echo "     compositing (rendering_pipelines): $comp"
  [[ $comp_k == 0 ]] || echo "       and by a constant: $comp_k"
  echo "     elsewhere: ${others:-none}; total $nmul (stat's design total: $hmul)"
  echo "     per module, one instance (stat -width: \$mul_<widest port>):"
  awk '
    /^=== design hierarchy ===/ { done = 1 }
    !done && /^=== / { mod = $2; sub(/^\$paramod\$[0-9a-f]*\\/, "", mod); sub(/^\\/, "", mod); k++; name[k] = mod }
    !done && $1 ~ /^\$mul(_|$)/ { line[k] = line[k] sprintf(" %s x%d", $1, $2) }
    END { for (i = 1; i <= k; i++) if (line[i] != "") printf "%s:%s\n", name[i], line[i] }' "$cw/coarse_hier.stat" \
    | sort | uniq -c | awk '{ c = $1; $1 = ""; sub(/^ /, ""); printf "       %s%s\n", $0, (c > 1 ? "  (" c " parameterisations alike)" : "") }'

  # ---- memory bits (flattened copy: one $mem_v2 cell per instance), as declared (memory_collect)
  # and as synthesis keeps them (memory -nomap: constant bit columns dropped, constant-address read
  # ports merged into wide ports, which can round a memory's size up to a power of two)
  memkinds() {  # RTLIL -> kind|words x bits|bits, one line per memory
    grep -v 'parameter .INIT' "$1" | awk '
      /^ *cell \$mem(_v2)? / { c = 1; next }
      c && /parameter \\MEMID/ { id = $3; gsub(/"/, "", id); gsub(/\\/, "", id) }
      c && /parameter \\SIZE/ { size = $3 }
      c && /parameter \\WIDTH/ { width = $3 }
      c && /^ *end$/ {
        k = id
        if (k ~ /(^|\.)rom_q$/) k = "weight ROM (rom_q)"
        else if (k ~ /(^|\.)box_q$/) k = "box weights (box_q)"
        else if (k ~ /(^|\.)j_delay\./ || k ~ /\.j_line\./) k = "j-delay lines"
        else if (k ~ /(^|\.)k_delay\./ || k ~ /\.k_line\./) k = "k-delay lines"
        else if (k ~ /(^|\.)left_folding_delay\./ || k ~ /\.left_line\./) k = "left-folding delay lines"
        else if (k ~ /(^|\.)lut_[rgba]_q$/) k = "transfer-function LUT"
        else if (k ~ /\.(t0i_q|t0j_q|d_q|a_q)$/) k = "shear slice tables"
        else if (k ~ /(^|\.)regs_q$/) k = "register file"
        else gsub(/\[[0-9]+\]/, "", k)
        print k "|" size "x" width "|" size * width; c = 0 }' | sort
  }
  memkinds "$cw/mems_declared.il" > "$cw/mems_declared.txt"
  memkinds "$cw/mems.il" > "$cw/mems.txt"
  total() { awk -F'|' '{ s += $3 } END { print s + 0 }' "$1"; }
  echo "   memory bits before mapping (\$mem_v2 WIDTH*SIZE): as declared (memory_collect) $(total "$cw/mems_declared.txt")" \
       "in $(awk 'END { print NR }' "$cw/mems_declared.txt") memories; after memory -nomap $(total "$cw/mems.txt")" \
       "in $(awk 'END { print NR }' "$cw/mems.txt")"
  awk -F'|' '
    FNR == 1 { f++ }
    { if (!($1 in seen)) { seen[$1] = 1; order[++nk] = $1 }
      if (f == 1) { n[$1]++; b1[$1] += $3; if (index(" " s1[$1] " ", " " $2 " ") == 0) s1[$1] = s1[$1] (s1[$1] != "" ? " " : "") $2 }
      else { m[$1]++; b2[$1] += $3; if (index(" " s2[$1] " ", " " $2 " ") == 0) s2[$1] = s2[$1] (s2[$1] != "" ? " " : "") $2 } }
    END {
      printf "     %-26s %28s %28s\n", "(words x bits)", "declared", "after memory -nomap"
      for (i = 1; i <= nk; i++) { k = order[i]
        printf "     %-26s %3d x %-12s %9d  %3d x %-12s %9d\n", k, n[k], (s1[k] != "" ? s1[k] : "-"), b1[k], m[k], (s2[k] != "" ? s2[k] : "-"), b2[k] } }' \
    "$cw/mems_declared.txt" "$cw/mems.txt"

  # ---- after synthesis
  cells=$(awk '/Number of cells/ && !n { print $NF; n = 1 }' "$cw/final.stat")
  ffs=$(awk '$1 ~ /^\$_.*DFF/ { s += $2 } END { print s + 0 }' "$cw/final.stat")
  memcells=$(awk '$1 ~ /^\$mem/ { s += $2 } END { print s + 0 }' "$cw/final.stat")
  ltp_len=$(sed -n 's/.*Longest topological path.*(length=\([0-9-]*\)).*/\1/p' "$cw/ltp.txt")
  ltp_from=$(awk '$1 == "0:" && !n { $1 = ""; sub(/^ /, ""); print; n = 1 }' "$cw/ltp.txt")
  ltp_to=$(awk '$1 ~ /^[0-9]+:$/ { l = $0 } END { sub(/^ *[0-9]+: /, "", l); sub(/ \(via .*/, "", l); print l }' "$cw/ltp.txt")
  ltp_ff=$(awk '$1 == "ff:" { $1 = ""; sub(/^ /, ""); sub(/ \(via .*/, ""); print }' "$cw/ltp.txt")
  loops=$(grep -c 'Detected loop' "$cw/synth.log" || true)
  latches=$(awk '/objects/ && !n { print $1; n = 1 }' "$cw/final_latches.txt")
  coarse_latches=$(awk '/objects/ && !n { print $1; n = 1 }' "$cw/coarse_latches.txt")
  problems=$(sed -n 's/.*[Ff]ound and reported \([0-9]*\) problems.*/\1/p' "$cw/final_check.txt")
  coarse_problems=$(sed -n 's/.*[Ff]ound and reported \([0-9]*\) problems.*/\1/p' "$cw/synth.log" | sed -n 1p)
  undriven=$(grep -c 'is used but has no driver' "$cw/synth.log" || true)
  echo "   after synthesis (flattened; memories kept as $memcells \$mem_v2 cells; abc -fast): $cells cells, $ffs flip-flops"
  echo "     longest topological path (ltp -noff): ${ltp_len:-?} cells, ${ltp_from:-?} -> ${ltp_to:-?}${ltp_ff:+ (into $ltp_ff)}"
  echo "     latches: ${latches:-?} (after proc: ${coarse_latches:-?})"
  echo "     check: ${problems:-?} problems, combinational loops: $([[ ${problems:-1} -eq 0 && $loops -eq 0 ]] && echo none || echo "see $cw/final_check.txt") (ltp: $loops loops)"
  if [[ ${coarse_problems:-0} -ne 0 ]]; then
    echo "     (synth's own check, after flatten and before opt: $coarse_problems problems, $undriven of them 'used but has no driver'; $cw/synth.log)"
  fi
  echo "   time / yosys peak memory: elaborate ${t_elaborate} s / ${m_elaborate} MB ($(toppasses "$cw/elaborate.log"))"
  echo "     coarse ${t_coarse} s / ${m_coarse} MB; synth ${t_synth} s / ${m_synth} MB ($(toppasses "$cw/synth.log"))"
  echo "   logs, scripts, netlists: $cw"
  if [[ ${latches:-1} -ne 0 || ${problems:-1} -ne 0 || $loops -ne 0 ]]; then status=1; fi
  unset value
done
exit $status

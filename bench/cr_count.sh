#!/bin/sh
# SPDX-License-Identifier: MIT
# Instruction counts (callgrind) of the robust call and of the stages of the
# correctly rounded path, per call, on every scene of bench/scenes.h and near_rim
# (bench/cr_count.c; make bench-cr-count). Columns: the robust call, the robust
# tangents alone, stage (a), and the robust tangents + stage (b) (portable build
# with libm's fma; the build the dispatcher chooses), and the latter with the
# solid angle (CR-6, CR-7), and with the directions too (CR-9: the full result's
# stage (b); the robust call asked for the tangents alone, as the entry asks). Usage: bench/cr_count.sh BINARY [N]
set -e
bin=$1
n=${2:-2000}
ir() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" "$n" 2>&1 >/dev/null |
        sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
printf 'scene\trobust\ttangents\tbounded\tdd_portable\tdd\tdd/robust\tdd_omega\tdd_all\n'
s=0
for name in generic far near_edge_on disks near_circles thin near_rim; do
    base=$(ir none $s)
    r=$(( ($(ir robust $s) - base) / n ))
    t=$(( ($(ir tangents $s) - base) / n ))
    b=$(( ($(ir bounded $s) - base) / n ))
    p=$(( ($(ir dd_portable $s) - base) / n ))
    d=$(( ($(ir dd $s) - base) / n ))
    o=$(( ($(ir dd_omega $s) - base) / n ))
    a=$(( ($(ir dd_all $s) - base) / n ))
    printf '%s\t%d\t%d\t%d\t%d\t%d\t%s\t%d\t%d\n' "$name" "$r" "$t" "$b" "$p" "$d" "$(echo "scale=2; $d / $r" | bc)" "$o" "$a"
    s=$((s + 1))
done

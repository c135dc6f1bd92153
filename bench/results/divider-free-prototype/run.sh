#!/bin/bash
# run.sh BIN extra : orowan simulate in a temp dir, the benchmark shear of docs/performance.md
b=$1; shift; d=$(mktemp -d); cd "$d"
$b simulate --N_x 100 --N_y 40 --relaxation_steps 200 --shear_steps 40000 --restitution 0.6 "$@" > /dev/null 2>&1; rc=$?; cd /; rm -rf $d; exit $rc

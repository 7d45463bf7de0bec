#!/bin/bash
# usage: run_set.sh BIN SET_NAME PRESET EXTRA_TOML SEEDS...
bin=$1; set=$2; preset=$3; extra=$4; shift 4
for s in "$@"; do
  cfg=cfg/${set}_s$s.toml
  printf 'preset = "%s"\nname = "%s_s%s"\n%b\n' "$preset" "$set" "$s" "$extra" > $cfg
  # seed goes in [pile]; extra must contain a [pile] table header last or none
  grep -q '^\[pile\]' $cfg || printf '[pile]\n' >> $cfg
  sed -i "/^\[pile\]/a seed = $s" $cfg
  /usr/bin/time -f "%e s %U user" nice -n 5 $bin deposit $cfg -o piles/${set}_s$s --force > logs/${set}_s$s.log 2>&1
done

#!/usr/bin/env bash
# Narrow-box storage measurements, before (base binary, 5f19402) and after (issue17).
N=/work/wt17/configs/granular/narrow_pbc.toml
W=/work/wt17/configs/granular/wide_pbc.toml
for b in base new; do
  for d in 110 410; do ./measure.sh /tmp/lf_${b}17 n${d}_$b $N --duration $d --set run.checkpoint_every=10; done
done
# write time: 60 units with a checkpoint every unit vs none, alternating
for r in 1 2 3; do
  for b in base new; do
    for e in 1 0; do
      /usr/bin/time -f "%e" -o wt_${b}_e${e}_r$r.txt /tmp/lf_${b}17 granular run $N --duration 60 --set run.checkpoint_every=$e --out wt_${b}_e${e}_r$r --quiet
    done
  done
done
for b in base new; do ./measure.sh /tmp/lf_${b}17 w210_$b $W --duration 210 --set run.checkpoint_every=50; done
echo done > narrow.done

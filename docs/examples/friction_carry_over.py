"""The paper's Fig. 11 question: does a fit at 0.5 N carry over to the other force levels?

LuGre fitted at 0.5 N (the paper's protocol) against Maxwell-slip fitted by NNLS, both predicting
every quasi-static SYNTHETIC record.
"""

from lmguide.experiments.friction.carry_over import carry_over
from lmguide.parameters.friction_synthetic import load_records

table = carry_over(load_records(freq_hz=0.5), 0.5)  # fit level 0.5 N; break-away measured from the records
for name in table.fits:
    worst = max(table.rel_residual[name])
    print(f"{name:22s} worst RMS residual / force range: {worst * 100:5.1f} %")
lugre_worst = max(table.rel_residual["lugre@0.5N"])
maxwell_worst = max(table.rel_residual["maxwell-slip@virgin"])

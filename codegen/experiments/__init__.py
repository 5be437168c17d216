"""The paper's experiments (Section 4), reproduced in simulation on the generated C.

Reusable pieces (each tested on its own):
- signals: least-squares sinusoid fit, frequency sweep (roads, disturbance and sensor
  noise are codegen.exogenous, shared with the studies);
- metrics: performance indices, -3 dB bandwidth, bands within / below a reference;
(the linear baselines, passive and LQ / LQG with an ideal force loop, are
codegen.mainloop.baselines, on codegen.linear);
- pd_search: the PD benchmark's gain search (the PD force loop itself is a system of
  codegen.spec like the others).
The experiments themselves: force_loop (4.1), complete_system (4.2), estimation (4.3);
runner.run_all writes figures, a JSON of every number and a Markdown report.
"""

"""The replay's expected CSV by Python alone: csv + float() to read, Controller.run, repr() to write
(the formatter the expected files were first written with)."""
import csv, sys
import numpy as np
from codegen import config, generate, extension
from codegen.binding import Controller
law, log, out = sys.argv[1:4]
ext = extension.load(generate.build_model(config.load()))
c = Controller(ext, law)
rows = list(csv.reader(open(log, newline="")))
head = [h.strip() for h in rows[0]]
U = np.array([[float(r[head.index(n)]) for n in c.input_names] for r in rows[1:]])
Y = c.run(U)
T = c.params["T"]
with open(out, "w", newline="") as f:
    f.write(",".join(["t"] + c.output_names) + "\n")
    for k, y in enumerate(Y):
        f.write(",".join([repr(k * T)] + [repr(float(v)) for v in y]) + "\n")

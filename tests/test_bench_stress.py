"""The bench's stress record reaches what it claims: both projection tails and faults."""
import numpy as np

from codegen import bench, binding


def test_stress_record_drives_the_tails_and_the_faults(ext, model):
    for name in ("arc", "marc", "lqg_marc"):
        block = model.block(name)
        E, U = bench.controller_record(ext, name, 64)
        Us, theta = bench.stress_record(block, U)
        c = binding.Controller(ext, name)
        d = block.defaults()
        col = {n: i for i, n in enumerate(c.output_names)}
        for k in range(len(Us)):
            c._x.theta_hat = theta[k]
            y = c.step(Us[k])
            phase = k % 8
            if phase in (0, 1):      # lower tail: pi(theta_hat) is the tanh tail, not theta_hat
                assert theta[k] < d["theta_1m"] and y[col["theta_hat_pi"]] != theta[k], (name, k)
            elif phase in (2, 3):
                assert theta[k] > d["theta_1M"] and y[col["theta_hat_pi"]] != theta[k], (name, k)
            elif phase in (5, 6):    # a non-finite input: a fault, spool 0
                assert y[col["fault"]] != 0 and y[col["x_sp"]] == 0, (name, k)
            else:
                assert y[col["theta_hat_pi"]] == theta[k] and y[col["fault"]] == 0, (name, k)
        assert np.isnan(Us[5::8, 0]).all() and np.isinf(Us[6::8, -1]).all()

"""The reference run in chunks is the reference run of one mapaccum, bit for bit."""
import numpy as np
import pytest

from codegen import simulate, verify


def _whole(loop, E):
    """The reference as one mapaccum over the whole record (the way it was built before
    the chunks), written out here from loop_step."""
    P, C = loop.plant, loop.controller
    pp, pc = P.defaults(), C.defaults()
    x0 = np.concatenate([simulate.initial_state(P, pp), simulate.initial_state(C, pc)])
    acc = simulate.loop_step(loop).mapaccum(E.shape[0])
    _, log = acc(x0, [pp[n] for n in P.names("params")], [pc[n] for n in C.names("params")], E.T)
    return np.array(log).T


@pytest.mark.parametrize("chunk", [simulate.CHUNK, 7])
def test_chunked_reference_is_bit_identical_to_one_mapaccum(model, chunk):
    for loop in model.loops:
        T = loop.controller.defaults()["T"]
        E = verify.scenario(loop, T, duration=(2 * simulate.CHUNK + 37) * T)  # a partial last chunk
        got = simulate.reference_run(loop, E, chunk=chunk)
        want = _whole(loop, E)
        assert got.shape == want.shape == (E.shape[0], len(loop.log_names()))
        assert np.array_equal(got.view(np.uint64), want.view(np.uint64)), loop.name

"""codegen/fastcsv: replay's C reader and writer must agree with float() and repr()."""
from pathlib import Path

import numpy as np
import pytest

from codegen import cli, fastcsv

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize("law,log", [("arc", "replay_log.csv"), ("marc", "replay_log.csv"),
                                     ("arc", "replay_log_plain.csv")])
def test_replay_output_is_byte_identical_to_the_repr_implementation(tmp_path, law, log):
    # replay_<law>.expected.csv was written by the replay of commit 99fce4e (the
    # `"%r" % value` formatter, np.fromstring parser) before fastcsv existed;
    # replay_marc.expected.csv again for issue 23's estimator by tests/data/replay_expected.py
    # (csv + float() to read, repr() to write: it gave the arc file byte for byte), and both
    # again by it when the filters were written with their state once (docs/embedded.md, EVA:
    # 1.3e-10 relative at most from before).
    # replay_log.csv has CRLF, a text column and padded cells (the general parser);
    # replay_log_plain.csv is the same data as plain rows (the C parser).
    out = tmp_path / "out.csv"
    assert cli.main(["replay", "--controller", law, "--input", str(DATA / log), "--output", str(out)]) == 0
    assert out.read_bytes() == (DATA / f"replay_{law}.expected.csv").read_bytes()


def _doubles(n: int) -> np.ndarray:
    rng = np.random.default_rng(7)
    bits = rng.integers(0, 2**63, n, dtype=np.int64).view(np.float64)     # every exponent
    scaled = rng.normal(0, 1, n) * 10.0 ** rng.integers(-25, 25, n)       # both layouts of repr
    short = np.round(rng.normal(0, 1e3, n), 3)                            # few digits
    special = np.array([0.0, -0.0, 1.0, 1e16, 1e15, 9999999999999998.0, 1e-4, 1e-5, 0.1, 5e-324,
                        np.nextafter(0.0, 1.0) * 3, 1.7976931348623157e308, 2.2250738585072014e-308,
                        123456789012345.125, 2.0**60, np.inf, -np.inf, np.nan, 100.0, 1e22, 1e23])
    pow2 = np.ldexp(1.0, np.arange(-1074, 1024))
    x = np.concatenate([bits, scaled, short, special, pow2])
    return np.concatenate([x, -x])


def test_fastcsv_writes_what_repr_writes():
    x = _doubles(100_000)
    assert fastcsv.reprs(x) == [repr(v) for v in x.tolist()]


def test_fastcsv_rows_layout():
    Y = np.array([[1.5, -0.0], [np.nan, 1e-7]])
    text = bytes(fastcsv.rows(Y, 3, 2e-4)).decode()
    assert text == f"{3 * 2e-4!r},1.5,-0.0\n{4 * 2e-4!r},nan,1e-07\n"


def test_fastcsv_reads_what_float_reads():
    x = _doubles(20_000)
    x = x[np.isfinite(x)]
    cells = [repr(v) for v in x.tolist()]
    cells += ["%.3e" % v for v in x[:5000]] + ["%.20f" % v for v in x[:2000] if abs(v) < 1e20]
    cells += ["0", "-0", "+1", "1.", ".5", "-.5e-3", "007", "1E5", "1e+0", "4.9e-324", "1e-400", "1e400",
              "123456789012345678901234567890", "0.000000000000000000000000000001"]
    cells = [c for c in cells if len(c) <= 64]
    cells += ["0"] * (-len(cells) % 3)
    block = "".join(",".join(cells[i:i + 3]) + ("\r\n" if i % 2 else "\n")
                    for i in range(0, len(cells), 3)).encode()
    m = fastcsv.parse(block, 3)
    assert m is not None and m.shape == (len(cells) // 3, 3)
    got, want = m.ravel(), np.array([float(c) for c in cells])
    assert np.array_equal(got.view(np.int64), want.view(np.int64))     # bit for bit, signs of zero too


@pytest.mark.parametrize("block", [b"1,2\n", b"1,2,3,4\n", b"1,2,\n", b"1, 2,3\n", b"1,nan,3\n",
                                   b"1,inf,3\n", b"1,1_0,3\n", b'1,"2",3\n', b"1,2,3\n\n", b"1,2,3\r4,5,6\n",
                                   b"1,2,3", b"1,0x1p3,3\n", b"1,e5,3\n", b"1,1e,3\n", b"1,.,3\n", b"1,-,3\n",
                                   b"1,2," + b"1" * 65 + b"\n", b"1,2,3\xc3\xa9\n"])
def test_fastcsv_leaves_anything_not_plain_to_the_general_parser(block):
    assert fastcsv.parse(block, 3) is None

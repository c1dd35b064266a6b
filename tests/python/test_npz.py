# SPDX-License-Identifier: BSD-3-Clause
"""`--format npz` (docs/outputs.md): numpy.load, a reader railvib did not
write, reads the CLI's .npz as one 1-D '<f8' array per CSV column, named as
the column, holding the CSV's doubles bit for bit; railvib.read_series and
railvib.free_field take the .npz as they take the CSV."""
import numpy as np
import pytest

import railvib
from conftest import EXAMPLES, read_csv, same_bits

STUDY = EXAMPLES / "thalys-mevergnies" / "A.toml"
# 0.3 s of a short run: a few hundred samples, every sleeper loaded by the leading bogie.
SETTINGS = ["--set", "simulation.duration=0.3", "--set", "simulation.dt=1e-3", "--no-plot"]


@pytest.fixture(scope="module")
def runs(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("npz")
    cli("simulate", STUDY, "-o", out / "csv", *SETTINGS)
    cli("simulate", STUDY, "-o", out / "npz", "--format", "npz", *SETTINGS)
    return out


@pytest.mark.parametrize("stem", ["ground_forces", "contact_forces"])
def test_numpy_reads_the_npz_as_the_csv(runs, stem):
    header, table = read_csv(runs / "csv" / f"{stem}.csv")
    with np.load(runs / "npz" / f"{stem}.npz") as z:
        assert z.files == header  # one array per column, in the CSV's order, units in the names
        for i, name in enumerate(header):
            a = z[name]
            assert a.dtype == np.dtype("<f8") and a.shape == (table.shape[0],)
            assert same_bits(a, table[:, i]), name


def test_read_series_takes_either_format(runs):
    csv = railvib.read_series(runs / "csv" / "ground_forces.csv")
    npz = railvib.read_series(str(runs / "npz" / "ground_forces.npz"))
    assert list(csv) == list(npz) and list(csv)[:2] == ["time_s", "sleeper_0"]
    for name in csv:
        assert same_bits(csv[name], npz[name]), name


def test_free_field_from_a_file_equals_the_run(runs, tmp_path):
    study = railvib.Study.load(STUDY, ["simulation.duration=0.3", "simulation.dt=1e-3", "soil.receivers=[9.0]"])
    # One soil set for the three calls: the cache gives the same bits as without it (docs/python.md).
    ff = dict(f_max_hz=40, impulse_s=0.5, threads=1, cache=True, cache_dir=tmp_path)
    from_run = railvib.free_field(study, railvib.simulate(study), **ff)
    for f in (runs / "csv" / "ground_forces.csv", runs / "npz" / "ground_forces.npz"):
        from_file = railvib.free_field(study, f, **ff)
        assert same_bits(from_file.velocity_m_s, from_run.velocity_m_s), f.name


def test_a_truncated_npz_is_an_input_error_naming_the_file(runs, tmp_path):
    data = (runs / "npz" / "ground_forces.npz").read_bytes()
    cut = tmp_path / "cut.npz"
    cut.write_bytes(data[: len(data) // 3])
    with pytest.raises(railvib.InputError, match="cut.npz"):
        railvib.read_series(cut)


@pytest.mark.parametrize("save", [np.savez, np.savez_compressed])
def test_railvib_reads_what_numpy_writes(runs, cli, tmp_path, save):
    # The other direction: numpy writes (stored or deflated), railvib reads,
    # and `analyze` finds the same metrics as from the CSV.
    header, table = read_csv(runs / "csv" / "ground_forces.csv")
    f = tmp_path / "forces.npz"
    save(f, **{name: table[:, i] for i, name in enumerate(header)})
    back = railvib.read_series(f)
    assert list(back) == header
    for i, name in enumerate(header):
        assert same_bits(back[name], table[:, i]), name
    for src, out in ((runs / "csv" / "ground_forces.csv", "a_csv"), (f, "a_npz")):
        cli("analyze", src, "--column", "sleeper_80", "-o", tmp_path / out, "--no-plot")
    for name in ("metrics.csv", "spectrum.csv", "third_octave.csv"):
        assert (tmp_path / "a_csv" / name).read_bytes() == (tmp_path / "a_npz" / name).read_bytes(), name


@pytest.mark.parametrize("array, why", [(np.zeros((3, 2)), "1-D"), (np.zeros(3, dtype=">f8"), "<f8"), (np.zeros(3, dtype=np.float32), "<f8")])
def test_an_npz_array_railvib_does_not_write_is_refused(tmp_path, array, why):
    f = tmp_path / "odd.npz"
    np.savez(f, time_s=np.arange(3.0), x=array)
    with pytest.raises(railvib.InputError, match=why):
        railvib.read_series(f)


def _npy(header, data=b"", magic=b"\x93NUMPY", version=b"\x01\x00"):
    h = header.encode("latin1")
    return magic + version + len(h).to_bytes(2, "little") + h + data


@pytest.mark.parametrize("member, why", [
    (_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }\n", b"\0" * 16), "truncated"),
    (_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }\n", b"\0" * 24), "data bytes"),
    (_npy("{'descr': '<f8', 'fortran_order': False, }\n", b"\0" * 8), "shape"),
    (_npy("{'fortran_order': False, 'shape': (1,), }\n", b"\0" * 8), "dtype"),
    (_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }\n", b"\0" * 8, magic=b"NOTNPY"), "magic"),
    (_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }\n", b"\0" * 8, version=b"\x09\x00"), "version"),
    (b"\x93NUMPY\x01\x00\xff\xff{", "truncated"),
])
def test_a_malformed_npy_member_is_refused_naming_the_file(tmp_path, member, why):
    import zipfile

    f = tmp_path / "hand.npz"
    with zipfile.ZipFile(f, "w") as z:
        z.writestr("x.npy", member)
    with pytest.raises(railvib.InputError, match=why) as e:
        railvib.read_series(f)
    assert "hand.npz" in str(e.value)

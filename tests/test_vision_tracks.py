"""TrackSet: construction, .npz round trip, CSV import."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from replan.geometry import pose_from_euler
from replan.tracks import TrackError, TrackSet, load_csv, load_tracks


def _tracks(n=20):
    rng = np.random.default_rng(3)
    t = np.arange(n) / 30.0
    hand = np.stack([pose_from_euler(rng.normal(size=3), rng.normal(size=3)) for _ in range(n)])
    box = np.repeat(pose_from_euler([0, 0, 0.3], [0.1, 0.2, 0.0])[None], n, axis=0)
    box[5:8] = np.nan
    return TrackSet.from_poses(t, {"hand": hand, "tray": box}, meta={"source": "unit", "fps": 30.0})


def test_npz_round_trip(tmp_path):
    ts = _tracks()
    back = TrackSet.load(ts.save(tmp_path / "t.npz"))
    assert back.names == ts.names and back.world_frame == "table"
    np.testing.assert_array_equal(back.timestamps_s, ts.timestamps_s)
    np.testing.assert_array_equal(back.poses, ts.poses)
    np.testing.assert_array_equal(back.valid, ts.valid)
    assert back.meta == {"source": "unit", "fps": 30.0}
    assert not back.valid_of("tray")[5:8].any() and back.valid_of("tray")[8]
    assert abs(back.fps - 30.0) < 1e-9


def test_bad_files_and_shapes(tmp_path):
    (tmp_path / "x.npz").write_text("not a zip")
    with pytest.raises(TrackError, match="not a replan track file"):
        TrackSet.load(tmp_path / "x.npz")
    with pytest.raises(TrackError, match="cannot read"):
        TrackSet.load(tmp_path / "missing.npz")
    with pytest.raises(TrackError, match="shape"):
        TrackSet(np.arange(3.0), ("a",), np.zeros((1, 2, 4, 4)), np.ones((1, 3), bool), np.ones((1, 3), bool))
    with pytest.raises(TrackError, match="increasing"):
        TrackSet.from_poses([0.0, 0.0], {"a": np.repeat(np.eye(4)[None], 2, axis=0)})
    with pytest.raises(TrackError, match="no track for 'jug'"):
        _tracks().pose("jug")


def test_csv_import(tmp_path):
    q = Rotation.from_euler("z", 30, degrees=True).as_quat()
    lines = ["# mocap export", "t_s,object,x_m,y_m,z_m,qx,qy,qz,qw,extra"]
    for k in range(4):
        lines.append(f"{k / 100},hand,{k * 0.01},0,0.2,0,0,0,1,x")
        if k != 2:
            lines.append(f"{k / 100},tray,0.1,0.2,0.0,{q[0]},{q[1]},{q[2]},{q[3]},y")
    (tmp_path / "m.csv").write_text("\n".join(lines))
    ts = load_tracks(str(tmp_path / "m.csv"))
    assert ts.names == ("hand", "tray") and ts.n_frames == 4 and ts.world_frame == "world"
    assert ts.valid_of("tray").tolist() == [True, True, False, True]
    np.testing.assert_allclose(ts.position("hand")[:, 0], [0, 0.01, 0.02, 0.03])
    np.testing.assert_allclose(ts.pose("tray")[0, :3, :3], Rotation.from_quat(q).as_matrix(), atol=1e-12)


@pytest.mark.parametrize("text,match", [
    ("t_s,object,x_m\n0,hand,1\n", "missing column"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n0,hand,a,0,0,0,0,0,1\n", "not a number"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n0,hand,0,0,0,0,0,0,0\n", "invalid pose"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n", "no data rows"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n0,hand,0,0,0,0,0,0,1\n0,hand,0,0,0,0,0,0,1\n", "twice"),
])
def test_csv_errors(tmp_path, text, match):
    (tmp_path / "m.csv").write_text(text)
    with pytest.raises(TrackError, match=match):
        load_csv(tmp_path / "m.csv")

"""omx_lib/io.py's atomic folder: a block that fails leaves the previous folder and no staging folder."""

from __future__ import annotations

import pytest

from omx_lib.io import atomic_dir


def test_a_folder_is_replaced_whole_or_not_at_all(tmp_path):
    folder = tmp_path / "videos"
    folder.mkdir()
    (folder / "old.gif").write_text("old")
    with pytest.raises(RuntimeError), atomic_dir(folder) as staging:
        (staging / "half.gif").write_text("half")
        raise RuntimeError("a render failed")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["videos"] and (folder / "old.gif").read_text() == "old"
    assert [p.name for p in folder.iterdir()] == ["old.gif"]
    with atomic_dir(folder) as staging:
        (staging / "new.gif").write_text("new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["videos"] and [p.name for p in folder.iterdir()] == ["new.gif"]

import pytest

from replan.catalog import Catalog
from replan.errors import CatalogError, UnknownInteractionPointError, UnknownObjectError

PAPER_TRAY_IPS = {
    "bottom-left corner", "bottom-right corner", "top-left corner", "top-right corner",
    "bottom-edge mid point", "top-edge mid point", "left-edge mid point", "right-edge mid point", "center",
}


def test_builtin_objects_have_the_papers_ip_names():
    c = Catalog.builtin()
    assert {"hand", "table", "tray", "sponge", "glass", "jug"} <= set(c.names)
    assert set(c.ip_names("tray")) == PAPER_TRAY_IPS
    assert set(c.ip_names("glass")) == {"left rim", "right rim", "center", "beside"}  # the paper's, and a place


def test_tray_ips_lie_on_the_top_face_and_match_its_size():
    c = Catalog.builtin()
    tray = c.get("tray")
    assert tray.body is not None and tray.body.size_m == (0.40, 0.30, 0.04)
    for ip in c.ip_names("tray"):
        x, y, z = c.ip_position("tray", ip)
        assert z == 0.0 and abs(x) <= 0.20 and abs(y) <= 0.15
    assert c.ip_position("tray", "top-left corner")[0] < 0 < c.ip_position("tray", "top-left corner")[1]


def test_glass_rim_ips_are_inside_the_wall_at_rim_height():
    c = Catalog.builtin()
    glass = c.get("glass")
    assert glass.body is not None
    inner_r = glass.body.size_m[0] / 2 - glass.body.wall_m
    left, right = c.ip_position("glass", "left rim"), c.ip_position("glass", "right rim")
    assert left[0] < 0 < right[0]
    assert abs(abs(right[0]) - (inner_r - 0.01)) < 1e-9
    assert left[2] == right[2] == glass.body.size_m[2]


def test_unknown_object_and_ip_list_the_known_ones():
    c = Catalog.builtin()
    with pytest.raises(UnknownObjectError, match="known: .*sponge.*tray"):
        c.get("spoon")
    with pytest.raises(UnknownInteractionPointError, match="'bottom corner' for tray; known: top-left corner"):
        c.ip_position("tray", "bottom corner")


def test_extra_fields_are_rejected_with_the_field_named():
    text = "version: 1\nobjects:\n  - name: cup\n    colour: red\n"
    with pytest.raises(CatalogError, match="colour"):
        Catalog.from_yaml_text(text)


def test_user_catalog_from_path_adds_and_overrides(tmp_path):
    p = tmp_path / "mine.yaml"
    p.write_text(
        "version: 1\nobjects:\n"
        "  - name: plate\n    markers: [{id: 7, size_m: 0.03}]\n"
        "    interaction_points: {center: [0, 0, 0.01], rim: [0.1, 0, 0.02]}\n"
        "  - name: tray\n    markers: [{id: 2, size_m: 0.05}]\n"
        "    interaction_points: {center: [0, 0, 0]}\n"
    )
    c = Catalog.load([p])
    assert c.ip_names("plate") == ("center", "rim")
    assert c.ip_names("tray") == ("center",)
    assert c.marker_owner(7) == "plate"
    assert "sponge" in c


def test_duplicate_marker_ids_are_an_error(tmp_path):
    p = tmp_path / "dup.yaml"
    p.write_text("version: 1\nobjects:\n  - name: cup\n    markers: [{id: 3, size_m: 0.03}]\n")
    with pytest.raises(CatalogError, match="marker id 3 used by both 'sponge' and 'cup'"):
        Catalog.load([p])


def test_bad_yaml_and_missing_file_are_clear(tmp_path):
    with pytest.raises(CatalogError, match="not valid YAML"):
        Catalog.from_yaml_text("objects: [")
    with pytest.raises(CatalogError, match="cannot read catalog"):
        Catalog.load([tmp_path / "nope.yaml"])

"""Arena files: strict parsing, errors naming the field, presets, the builder."""

import math
import tomllib

import numpy as np
import pytest

import animat


def replace(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


BAD_CASES = [
    # (description, edit of the box arena, field named in the error)
    ("unknown key in a table", ("radius = 0.15", "radius = 0.15\nwheels = 2"), "robot.wheels"),
    ("unknown top-level table", ("[robot]", "[roobot]\n[robot]"), "roobot"),
    ("unknown key in a wall", ('color = "#808080"', 'colour = "#808080"'), "walls[0].colour"),
    ("wrong type", ("size = [4.0, 3.0]", 'size = "big"'), "arena.size"),
    ("wrong type in a list", ("at = [3.2, 2.2]", 'at = [3.2, "x"]'), "landmarks[0].at[1]"),
    ("non-finite number", ("at = [3.2, 2.2]", "at = [nan, 2.2]"), "landmarks[0].at[0]"),
    ("infinite number", ("radius = 0.15", "radius = inf"), "robot.radius"),
    ("non-positive size", ("size = [4.0, 3.0]", "size = [4.0, 0.0]"), "arena.size[1]"),
    ("negative size", ("size = [4.0, 3.0]", "size = [-4.0, 3.0]"), "arena.size[0]"),
    ("zero-length wall", ("to = [2.0, 1.8]", "to = [2.0, 0.0]"), "walls[0].to"),
    ("wall outside", ("to = [2.0, 1.8]", "to = [2.0, 9.0]"), "walls[0].to"),
    ("landmark outside", ("at = [3.2, 2.2]", "at = [5.2, 2.2]"), "landmarks[0].at"),
    ("pillar overlapping a wall", ("at = [3.2, 2.2]", "at = [2.05, 1.0]"), "landmarks[0].at"),
    ("card not on a wall", ("at = [0.0, 1.5]", "at = [1.0, 1.5]"), "landmarks[1].at"),
    ("robot start outside", ("start = [1.0, 1.0, 0.0]", "start = [9.0, 1.0, 0.0]"), "robot.start"),
    (
        "robot start overlapping a wall",
        ("start = [1.0, 1.0, 0.0]", "start = [1.9, 1.0, 0.0]"),
        "robot.start",
    ),
    (
        "robot start overlapping a pillar",
        ("start = [1.0, 1.0, 0.0]", "start = [3.1, 2.1, 0.0]"),
        "robot.start",
    ),
    ("bad colour", ('color = "#d02020"', 'color = "red"'), "landmarks[0].color"),
    (
        "bad pattern",
        ('color = "#808080"', 'color = "#808080"\npattern = "dots"'),
        "walls[0].pattern",
    ),
    (
        "glyph without glyph pattern",
        ('color = "#808080"', 'color = "#808080"\nglyph = "A"'),
        "walls[0].glyph",
    ),
    (
        "unknown glyph",
        ('color = "#808080"', 'color = "#808080"\npattern = "glyph"\nglyph = "AB"'),
        "walls[0].glyph",
    ),
    ("zone without shape", ("radius = 0.3", "name = 'x'"), "zones[0]"),
    ("unknown zone kind", ('kind = "food"', 'kind = "cake"'), "zones[0].kind"),
    (
        "bad camera",
        (
            "radius = 0.15",
            "radius = 0.15\ncamera = { columns = 0, rows = 4, fov = 90.0, vfov = 40.0, "
            "height = 0.3, range = 5.0 }",
        ),
        "robot.camera.columns",
    ),
    (
        "negative noise",
        ("radius = 0.15", "radius = 0.15\nnoise = { compass = -1.0 }"),
        "robot.noise.compass",
    ),
]


@pytest.mark.parametrize("desc,edit,field", BAD_CASES, ids=[c[0] for c in BAD_CASES])
def test_bad_arena_raises_naming_the_field(box_text, desc, edit, field):
    text = replace(box_text, *edit)
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(text)
    err = info.value
    assert isinstance(err, animat.AnimatError) and isinstance(err, ValueError)
    assert err.field == field, f"{desc}: {err}"
    assert field in str(err)


def test_process_survives_a_burst_of_bad_inputs(box_text):
    for _ in range(3):
        for _, edit, _ in BAD_CASES:
            with pytest.raises(animat.AnimatError):
                animat.Arena.parse(replace(box_text, *edit))
    assert animat.Arena.parse(box_text).name == "box"


def test_syntax_error_is_an_arena_error():
    with pytest.raises(animat.ArenaError, match="line"):
        animat.Arena.parse("[arena]\nsize = [4.0, 3.0\n")


def test_a_text_too_broken_to_name_a_field_names_the_document():
    # Were fields "[[" and the bytes themselves; a missing table was named by its neighbour.
    for text, field in (
        ("[[[", "document"),
        ("\u00ff\u00fe", "document"),
        ("[robot]\nradius = 0.1\n", "arena"),
        ("[arena]\nsize = [3, 3]\n[[walls]]\nfrom = [1, 1]\n", "walls[0].to"),
    ):
        with pytest.raises(animat.ArenaError) as e:
            animat.Arena.parse(text)
        assert e.value.field == field, (text, e.value)


def test_missing_required_key():
    with pytest.raises(animat.ArenaError, match="size"):
        animat.Arena.parse("[arena]\nname = 'x'\n")


def test_toml_round_trip(box):
    again = animat.Arena.parse(box.to_toml())
    assert again == box
    assert again.to_dict() == box.to_dict()


def test_load_reads_files_and_reports_missing(tmp_path, box_text):
    p = tmp_path / "a.toml"
    p.write_text(box_text)
    assert animat.Arena.load(p).name == "box"
    with pytest.raises(animat.AnimatIOError) as info:
        animat.Arena.load(tmp_path / "missing.toml")
    assert isinstance(info.value, OSError)
    assert info.value.field == "path" and "missing.toml" in str(info.value)


def test_presets_all_load_and_round_trip():
    names = animat.presets()
    assert {"open-field", "two-rooms", "t-maze", "plus-maze", "home-lab"} <= set(names)
    for name in names:
        a = animat.Arena.preset(name)
        assert a.name == name
        assert animat.Arena.parse(a.to_toml()) == a


def test_unknown_preset_lists_the_known_ones():
    with pytest.raises(animat.ParameterError, match="open-field"):
        animat.Arena.preset("no-such-arena")


def test_open_field_is_paper_000s_room():
    d = animat.Arena.preset("open-field").to_dict()
    assert d["arena"]["size"] == [7.0, 7.0]
    assert len(d["landmarks"]) >= 10
    colours = {lm["color"] for lm in d["landmarks"]}
    assert len(colours) == len(d["landmarks"]), "every cue is distinct"


def test_builder_matches_the_file_format(box):
    built = (
        animat.ArenaBuilder("box", size=(4, 3))
        .wall((2, 0), (2, 1.8), color="#808080")
        .pillar((3.2, 2.2), radius=0.1, color="#d02020")
        .card((0, 1.5), color="#20c020")
        .zone("food", (3.3, 0.7), radius=0.3)
        .robot(start=(1, 1, 0), radius=0.15)
        .build()
    )
    assert built == box


def test_builder_errors_name_the_field():
    b = animat.ArenaBuilder("x", size=(4, 3)).wall((1, 1), (1, 1))
    with pytest.raises(animat.ArenaError) as info:
        b.build()
    assert info.value.field == "walls[0].to"
    with pytest.raises(animat.ArenaError) as info:
        animat.ArenaBuilder("x", size=(4, 3)).robot(start=(0.05, 1, 0)).build()
    assert info.value.field == "robot.start"
    with pytest.raises(animat.ArenaError) as info:
        animat.ArenaBuilder("x", size=(4, math.nan)).build()
    assert info.value.field == "arena.size[1]"


def test_default_start_is_the_centre():
    a = animat.ArenaBuilder("x", size=(4, 3)).build()
    x, y, h = animat.World(a).pose
    assert (x, y, h) == pytest.approx((2.0, 1.5, 0.0), abs=1e-6)
    blocked = (
        animat.ArenaBuilder("x", size=(4, 3)).pillar((2, 1.5), color="#ffffff", radius=0.3).build()
    )
    with pytest.raises(animat.ArenaError, match="robot.start"):
        animat.World(blocked)


def test_a_duplicated_key_is_named_with_its_table(box_text):
    text = replace(box_text, 'color = "#808080"', 'color = "#808080"\ncolor = "#808080"')
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(text)
    assert info.value.field == "walls[0]"
    assert str(info.value) == 'walls[0]: duplicate key "color" (line 10)'
    text = replace(box_text, "radius = 0.15", "radius = 0.15\ncamera = { rows = 1, rows = 2 }")
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(text)
    assert info.value.field == "robot.camera" and '"rows"' in str(info.value)
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(box_text + "\n[robot]\n")
    assert info.value.field == "robot" and "duplicate table" in str(info.value)


def test_numbers_beyond_their_bounds_name_the_field_and_the_bound(box_text):
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(replace(box_text, "size = [4.0, 3.0]", "size = [1e39, 3.0]"))
    assert str(info.value) == "arena.size[0]: must be at most 1000 m (f32 physics), got 1e39"
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(replace(box_text, "radius = 0.15", "radius = 0.15\nmax_speed = 1e4"))
    assert info.value.field == "robot.max_speed" and "at most 10 m/s" in str(info.value)
    # Angles of any size are fine: they are wrapped exactly.
    start = "start = [1.0, 1.0, 0.0]"
    animat.Arena.parse(replace(box_text, start, "start = [1.0, 1.0, 1e300]"))


def test_a_lone_surrogate_is_an_arena_error_naming_where_it_is(box_text):
    text = replace(box_text, 'name = "box"', 'name = "b\ud800x"')
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(text)
    assert info.value.field == "arena.name" and "U+D800" in str(info.value)
    assert "(line 3)" in str(info.value)
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse("\udfff")
    assert info.value.field == "document"
    d = animat.Arena.parse(box_text).to_dict()
    d["walls"][0]["color"] = "#80\ud80080"
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.from_dict(d)
    assert info.value.field == "walls[0].color"
    with pytest.raises(animat.ArenaError) as info:
        animat.ArenaBuilder("\ud800", size=(4, 3)).build()
    assert info.value.field == "arena.name"
    with pytest.raises(animat.ParameterError) as info:
        animat.Arena.preset("open-\ud800")
    assert info.value.field == "name"


def test_a_dict_that_is_not_plain_data_names_the_value():
    cases = [
        ({"arena": {"size": {4, 3}}}, "arena.size", "set"),
        ({"arena": {"size": [4, float("nan")]}}, "arena.size[1]", "finite"),
        ({"arena": {"size": [4, 3]}, 1: {}}, "document", "not a str"),
        ([{"arena": {}}], "document", "dict"),
    ]
    for data, field, words in cases:
        with pytest.raises(animat.ArenaError) as info:
            animat.Arena.from_dict(data)
        assert info.value.field == field and words in str(info.value), info.value
    with pytest.raises(animat.ArenaError) as info:
        animat.ArenaBuilder("x", size=("wide", 3)).build()
    assert info.value.field == "arena.size[0]"


@pytest.mark.parametrize(
    ("text", "field"),
    [
        ("[arena]\nsize = [4.0, 3.0, 5.0]\n", "arena.size"),
        ("[arena]\nsize = [4.0, 3.0]\n[robot]\nstart = [1.0, 1.0, 0.0, 9.0]\n", "robot.start"),
        (
            '[arena]\nsize = [4.0, 3.0]\n[[zones]]\nkind = "goal"\nat = [1, 1, 1]\nradius = 0.2\n',
            "zones[0].at",
        ),
    ],
)
def test_a_list_longer_than_its_field_is_refused_not_cut(text, field):
    # A fixed-size field (a point, a size) given too many numbers was cut without a word.
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.parse(text)
    assert info.value.field == field and "items" in str(info.value), info.value
    with pytest.raises(animat.ArenaError) as info:
        animat.Arena.from_dict(tomllib.loads(text))
    assert info.value.field == field and "more items than it takes" in str(info.value)


def test_arena_and_panorama_figures_name_their_bad_arguments(tmp_path):
    # A preset name was an AttributeError, an unknown suffix matplotlib's ValueError, an
    # empty image a ZeroDivisionError; a path under a file said "File exists".
    from animat import plots

    arena = animat.Arena.preset("open-field")
    (tmp_path / "a-file").write_text("")
    png = tmp_path / "x.png"
    for bad, path, field in (
        (arena, tmp_path / "x.xyz", "path"),
        ("no-such-arena", png, "arena"),
        (tmp_path / "missing.toml", png, "arena"),
        (5, png, "arena"),
    ):
        with pytest.raises(animat.ParameterError) as e:
            plots.save_arena(bad, path)
        assert e.value.field == field, str(e.value)
    with pytest.raises(animat.AnimatIOError, match="a-file is a file, not a folder") as e:
        plots.save_arena(arena, tmp_path / "a-file" / "x.png")
    assert e.value.field == "path"
    for image, kw, field in (
        (np.zeros((0, 0, 3), np.uint8), {}, "image"),
        (np.zeros((4, 8, 5), np.uint8), {}, "image"),
        (np.zeros((4, 8, 3), np.uint8), {"fov": 0}, "fov"),
    ):
        with pytest.raises(animat.ParameterError) as e:
            plots.save_panorama(image, tmp_path / "p.png", **kw)
        assert e.value.field == field
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file"]
    assert plots.save_arena("open-field", tmp_path / "a.png").stat().st_size > 0
    assert plots.save_arena(arena.to_dict(), tmp_path / "a.svg").stat().st_size > 0


def test_an_arena_without_a_start_is_drawn_with_the_robot_where_the_world_puts_it():
    # `to_dict` leaves a defaulted start out; the figure drew no robot.
    from matplotlib.patches import Circle

    from animat import plots

    arena = animat.Arena.parse('[arena]\nname = "x"\nsize = [3.0, 2.0]\n')
    fig = plots.arena_figure(arena, start=True)
    discs = [p for p in fig.axes[0].patches if isinstance(p, Circle)]
    assert [tuple(c.center) for c in discs] == [animat.World(arena).pose[:2]]

//! A cue card lies on a wall face: within the face's ends, no higher than its wall, and
//! on the outline's wall (not the frame's) when the arena has an outline.

use animat_world::{ArenaConfig, ErrorKind};

/// A 6 × 4 m room with a 2 m wall 0.5 m high from (3, 1) to (3, 3), and one card.
fn room(card: &str) -> String {
    format!(
        r##"
[arena]
size = [6.0, 4.0]
wall_height = 1.0

[[walls]]
from = [3.0, 1.0]
to = [3.0, 3.0]
thickness = 0.1
height = 0.5

[[landmarks]]
kind = "card"
color = "#00ff00"
{card}

[robot]
start = [1.0, 1.0, 0.0]
"##
    )
}

fn refused(text: &str) -> (String, String) {
    let e = ArenaConfig::from_toml(text).expect_err("must be refused");
    assert_eq!(e.kind, ErrorKind::Arena, "{e}");
    (e.field, e.message)
}

#[test]
fn a_card_fits_its_face_or_names_its_width() {
    // The outer wall x = 0 is 4 m long: a 4 m card centred on it fits, 4.2 m does not.
    ArenaConfig::from_toml(&room("at = [0.0, 2.0]\nwidth = 4.0")).unwrap();
    let (field, message) = refused(&room("at = [0.0, 2.0]\nwidth = 4.2"));
    assert_eq!(field, "landmarks[0].width");
    assert!(message.contains("runs past the ends"), "{message}");
    // Off centre: 1 m wide at 0.3 m from the end of the face overruns by 0.2 m.
    let (field, _) = refused(&room("at = [0.0, 0.3]\nwidth = 1.0"));
    assert_eq!(field, "landmarks[0].width");
    // On the interior wall's west face (x = 2.95), 2 m long: 1.9 m fits, 10 m does not.
    ArenaConfig::from_toml(&room(
        "at = [2.95, 2.0]\nwidth = 1.9\nheight = 0.4\nbottom = 0.1",
    ))
    .unwrap();
    let (field, _) = refused(&room(
        "at = [2.95, 2.0]\nwidth = 10.0\nheight = 0.4\nbottom = 0.1",
    ));
    assert_eq!(field, "landmarks[0].width");
}

#[test]
fn a_card_does_not_rise_above_its_wall() {
    // The interior wall is 0.5 m high: a card up to 0.8 m (the default top) floats.
    let (field, message) = refused(&room("at = [2.95, 2.0]\nwidth = 0.5"));
    assert_eq!(field, "landmarks[0].height");
    assert!(message.contains("0.5 m high"), "{message}");
    // On the 1 m outer wall, a top at 1 m fits and 1.5 m does not.
    ArenaConfig::from_toml(&room("at = [6.0, 2.0]\nwidth = 0.5\nheight = 1.0")).unwrap();
    let (field, _) = refused(&room("at = [6.0, 2.0]\nwidth = 0.5\nheight = 1.5"));
    assert_eq!(field, "landmarks[0].height");
}

#[test]
fn with_an_outline_a_card_lies_on_the_outline_wall() {
    let l_room = |at: &str| {
        format!(
            "[arena]\nsize = [4.0, 4.0]\n\
             outline = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [2.0, 2.0], [2.0, 4.0], [0.0, 4.0]]\n\
             [[landmarks]]\nkind = \"card\"\nat = {at}\nwidth = 0.4\ncolor = \"#ff0000\"\n\
             [robot]\nstart = [1.0, 1.0, 0.0]\n"
        )
    };
    ArenaConfig::from_toml(&l_room("[3.0, 2.0]")).unwrap();
    ArenaConfig::from_toml(&l_room("[1.0, 4.0]")).unwrap();
    // On the frame's top side, but outside the L: there is no wall there.
    let (field, message) = refused(&l_room("[3.0, 4.0]"));
    assert_eq!(field, "landmarks[0].at", "{message}");
}

#[test]
fn a_key_of_the_other_kind_is_refused_unless_it_keeps_its_default() {
    // A card's radius would be ignored: refused, but the default a saved arena writes loads.
    let (field, message) = refused(&room("at = [0.0, 2.0]\nradius = 0.3"));
    assert_eq!(field, "landmarks[0].radius");
    assert!(message.contains("only a pillar has a radius"), "{message}");
    ArenaConfig::from_toml(&room("at = [0.0, 2.0]\nradius = 0.1")).unwrap();
    // Likewise a pillar's width.
    let pillar = |extra: &str| {
        room("at = [0.0, 2.0]").replace(
            "[robot]",
            &format!("[[landmarks]]\nkind = \"pillar\"\nat = [1.5, 2.5]\ncolor = \"#ff0000\"\n{extra}\n\n[robot]"),
        )
    };
    let (field, message) = refused(&pillar("width = 0.2"));
    assert_eq!(field, "landmarks[1].width");
    assert!(message.contains("only a card has a width"), "{message}");
    ArenaConfig::from_toml(&pillar("width = 0.5")).unwrap();
    let saved = ArenaConfig::from_toml(&pillar("radius = 0.2")).unwrap();
    ArenaConfig::from_toml(&saved.to_toml()).unwrap();
}

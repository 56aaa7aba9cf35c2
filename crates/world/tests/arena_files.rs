//! Arena files: presets load, TOML round trips, errors name their field.

use std::path::PathBuf;

use animat_world::{ArenaConfig, ErrorKind, World, WorldOptions};

fn presets() -> Vec<(String, String)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../python/animat/arenas");
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .expect("preset folder exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            (
                p.file_stem().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    out.sort();
    out
}

#[test]
fn every_preset_loads_builds_and_round_trips() {
    let all = presets();
    assert!(all.len() >= 5);
    for (name, text) in all {
        let cfg = ArenaConfig::from_toml(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(cfg.arena.name, name);
        let again = ArenaConfig::from_toml(&cfg.to_toml())
            .unwrap_or_else(|e| panic!("{name} round trip: {e}"));
        assert_eq!(again, cfg, "{name}: TOML round trip");
        let json = serde_json::to_string(&cfg).unwrap();
        assert_eq!(
            ArenaConfig::from_json(&json).unwrap(),
            cfg,
            "{name}: JSON round trip"
        );
        World::new(cfg, WorldOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

#[test]
fn errors_name_the_field() {
    let cases = [
        ("[arena]\nsize = [3.0, 3.0]\ncolour = 1\n", "arena.colour"),
        ("[arena]\nsize = [3.0, 0.0]\n", "arena.size[1]"),
        ("[arena]\nsize = [3.0, nan]\n", "arena.size[1]"),
        ("[arena]\nsize = [3.0, 3.0]\n[[walls]]\nfrom = [1.0, 1.0]\nto = [1.0, 1.0]\n", "walls[0].to"),
        ("[arena]\nsize = [3.0, 3.0]\n[[landmarks]]\nkind = \"pillar\"\nat = [4.0, 1.0]\ncolor = \"#ffffff\"\n", "landmarks[0].at"),
        ("[arena]\nsize = [3.0, 3.0]\n[robot]\nstart = [0.1, 1.0, 0.0]\n", "robot.start"),
        (
            "[arena]\nsize = [3.0, 3.0]\n[[zones]]\nkind = \"food\"\nname = \"src\"\nat = [1.0, 1.0]\n\
             radius = 0.3\n[[zones]]\nkind = \"water\"\nname = \"src\"\nat = [2.0, 2.0]\nradius = 0.3\n",
            "zones[1].name",
        ),
    ];
    for (text, field) in cases {
        let e = ArenaConfig::from_toml(text).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Arena);
        assert_eq!(e.field, field, "{text}: {e}");
    }
}

#[test]
fn a_list_longer_than_its_field_is_refused_not_cut() {
    // serde fills a fixed-size field from the first numbers and would drop the rest.
    let cases = [
        (
            "[arena]\nsize = [4.0, 4.0, 5.0]\n",
            "arena.size",
            "must have 2 items, got 3",
        ),
        (
            "[arena]\nsize = [4.0, 4.0]\n[[walls]]\nfrom = [1, 1, 9]\nto = [2, 2]\n",
            "walls[0].from",
            "got 3",
        ),
        (
            "[arena]\nsize = [4.0, 4.0]\noutline = [[0, 0], [4, 0], [4, 4, 7], [0, 4]]\n",
            "arena.outline[2]",
            "got 3",
        ),
        (
            "[arena]\nsize = [4.0, 4.0]\n[robot]\nstart = [1, 1, 0, 0]\n",
            "robot.start",
            "must have 3 items, got 4",
        ),
    ];
    for (text, field, message) in cases {
        let e = ArenaConfig::from_toml(text).unwrap_err();
        assert_eq!(e.field, field, "{e}");
        assert!(e.to_string().contains(message), "{e}");
    }
    let json = r#"{"arena": {"size": [4.0, 4.0, 1.0]}}"#;
    let e = ArenaConfig::from_json(json).unwrap_err();
    assert_eq!(e.field, "arena.size");
    assert!(e.to_string().contains("more items than it takes"), "{e}");
    // Lists of any length stay lists of any length.
    let ok = "[arena]\nsize = [4.0, 4.0]\n[[robot.range]]\nname = \"ir\"\nangles = [0.0, 90.0, 180.0]\nmax_range = 0.5\n";
    assert!(ArenaConfig::from_toml(ok).is_ok());
}

#[test]
fn a_byte_that_is_not_utf8_names_its_key_or_the_document() {
    let dir = std::env::temp_dir().join(format!("animat-utf8-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let load = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let e = ArenaConfig::load(&path).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Arena, "{e}");
        assert!(e.message.contains("not UTF-8"), "{e}");
        e.field
    };
    // In a TOML file, the key whose value holds the byte.
    let field = load(
        "key.toml",
        b"[arena]\nsize = [4.0, 4.0]\nname = \"caf\xe9\"\n",
    );
    assert_eq!(field, "arena.name");
    // A binary file: its first bytes are no key (it named "8o" before).
    let field = load("binary.toml", b"8o\x9f\x00\xff\x10junk");
    assert_eq!(field, "document");
    std::fs::remove_dir_all(&dir).ok();
}

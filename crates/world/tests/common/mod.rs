//! Arenas shared by the world crate's tests that compare the caster with rapier.

/// The TOML text of preset `name` (`python/animat/arenas/NAME.toml`).
pub fn preset_text(name: &str) -> String {
    let path = format!(
        "{}/../../python/animat/arenas/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// An L-shaped outline room with slanted interior walls, a low box and pillars.
pub const OUTLINE: &str = r##"
[arena]
size = [6.0, 5.0]
outline = [[0.0, 0.0], [6.0, 0.0], [6.0, 2.0], [3.5, 2.6], [3.0, 5.0], [0.0, 5.0]]
[[walls]]
from = [0.8, 0.7]
to = [2.3, 1.9]
thickness = 0.12
[[walls]]
from = [1.0, 3.9]
to = [2.1, 3.3]
thickness = 0.3
height = 0.4
[[landmarks]]
kind = "pillar"
at = [4.5, 1.0]
radius = 0.2
height = 0.5
color = "#2040d0"
[[landmarks]]
kind = "pillar"
at = [0.7, 2.6]
radius = 0.35
color = "#d02020"
[[landmarks]]
kind = "card"
at = [6.0, 1.0]
width = 0.5
color = "#20c020"
[robot]
start = [2.5, 0.6, 0.0]
"##;

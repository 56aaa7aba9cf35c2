//! Arenas without a person or a ceiling camera step, sense and render bit for bit as
//! they did before those were added, with free flight and without it. The fingerprints
//! below were computed by this very test on the commit before the person and the ceiling
//! camera (8421895), and again when contact recycling was turned off for free flight
//! (rapier reused contacts up to 5 cm stale, which made the contacts depend on the
//! steps before: see `free_flight.rs`).

use animat_world::{ArenaConfig, SenseRequest, World, WorldOptions};

struct Fnv(u64);

impl Fnv {
    fn eat(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 ^= *b as u64;
            self.0 = self.0.wrapping_mul(0x100_0000_01b3);
        }
    }
    fn f64(&mut self, v: f64) {
        self.eat(&v.to_bits().to_le_bytes());
    }
}

fn fingerprint(preset: &str, noise: &str) -> u64 {
    let with = fingerprint_with(preset, noise, true);
    assert_eq!(
        with,
        fingerprint_with(preset, noise, false),
        "{preset}: free flight"
    );
    with
}

fn fingerprint_with(preset: &str, noise: &str, free: bool) -> u64 {
    let text = std::fs::read_to_string(format!(
        "{}/../../python/animat/arenas/{preset}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let text = text + noise;
    let cfg = ArenaConfig::from_toml(&text).unwrap();
    let mut w = World::new(cfg, WorldOptions { seed: 7, dt: 0.05 }).unwrap();
    w.set_free_flight(free);
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    for k in 0..600 {
        let turn = if (k / 50) % 2 == 0 { 0.6 } else { -0.9 };
        w.step(0.4, turn).unwrap();
        let p = w.sense(SenseRequest {
            camera: k % 100 == 0,
            landmarks: true,
            range: true,
        });
        for v in w.pose() {
            h.f64(v);
        }
        h.f64(p.compass);
        for v in p.odometry.pose {
            h.f64(v);
        }
        for g in &p.range {
            for v in &g.values {
                h.eat(&v.to_bits().to_le_bytes());
            }
        }
        for l in &p.landmarks {
            h.eat(&l.id.to_le_bytes());
            h.eat(&l.azimuth.to_bits().to_le_bytes());
        }
        if let Some(pano) = &p.panorama {
            h.eat(&pano.pixels);
        }
        h.eat(&[p.bump as u8]);
    }
    h.eat(&w.render().pixels);
    h.0
}

const NOISE: &str = "\n[robot.noise]\ncompass = 2.0\nodometry_distance = 0.05\n\
                     odometry_turn = 0.05\nrange = 0.01\nlandmark_azimuth = 1.0\ncamera = 3.0\n";

#[test]
fn worlds_without_a_person_are_unchanged() {
    let got = [
        fingerprint("home-lab", ""),
        fingerprint("two-rooms", ""),
        fingerprint("open-field", ""),
    ];
    println!("fingerprints {got:#x?}");
    assert_eq!(got, EXPECTED);
}

#[test]
fn noisy_worlds_without_a_person_are_unchanged() {
    let got = fingerprint("two-rooms", NOISE);
    println!("noisy fingerprint {got:#x}");
    assert_eq!(got, EXPECTED_NOISY);
}

const EXPECTED: [u64; 3] = [
    0x0bdb_56a5_1d22_81f3,
    0x9217_9936_f10c_096d,
    0x5072_cb42_0837_17bf,
];
const EXPECTED_NOISY: u64 = 0x1dd7_3c8c_8f3a_d10f;

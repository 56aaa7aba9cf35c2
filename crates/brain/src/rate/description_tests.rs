//! The network description: the paper's file builds with the expected counts, gains
//! are applied and checked, bad descriptions and misuse name the field or the area.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::description::{NetworkDescription, Plasticity};
use super::network::{Network, NetworkError};
use super::network_tests::{close, HAND};
use super::plasticity::Reward;

fn net(toml: &str) -> Network {
    Network::new(&NetworkDescription::from_toml(toml).unwrap(), 1).unwrap()
}

#[test]
fn the_paper_description_parses_and_builds_with_the_expected_counts() {
    let desc = NetworkDescription::paper003();
    assert_eq!(desc.areas.len(), 20, "19 areas of Table A1 + TR");
    assert_eq!(
        desc.projections.len(),
        38,
        "29 (A2) + 7 (A3) + CA1→Mhdg + HD→Mhdg"
    );
    let gains = desc.projections.iter().filter(|p| p.gain != 1.0).count();
    assert_eq!(gains, 10, "the input gains of docs/reproduction.md");
    let bcm = desc
        .projections
        .iter()
        .filter(|p| matches!(p.plasticity, Plasticity::Bcm(_)));
    assert_eq!(bcm.count(), 7);
    let n = Network::paper003(1);
    assert_eq!(n.area_count(), 20);
    assert_eq!(n.neuron_count(), 8684 + 100);
    let synapses = n.synapse_count();
    assert!((110_000..150_000).contains(&synapses), "{synapses}");
    assert_eq!(n.activity("CA1").unwrap().len(), 400);
    assert_eq!(n.activity("Mhdg").unwrap().len(), 60);
    // The network runs: drive the inputs, 13 cycles, activity reaches CA1 and Mhdg.
    let mut n = n;
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let shape: Vec<f32> = (0..256).map(|_| rng.random::<f32>()).collect();
    let color: Vec<f32> = (0..48).map(|i| if i < 12 { 1.0 } else { 0.0 }).collect();
    let mut hd = Vec::new();
    super::HeadDirectionCells::default().activity(1.0, &mut hd);
    n.set_input("V1shape", &shape).unwrap();
    n.set_input("V1color", &color).unwrap();
    n.set_input("HD", &hd).unwrap();
    n.run_and_learn(13, Reward::None);
    for a in n.areas() {
        assert!(
            a.activity.iter().all(|x| (0.0..=1.0).contains(x)),
            "{}",
            a.name
        );
    }
    // With the input gains (docs/reproduction.md) the activity reaches the
    // hippocampus proper and the motor area.
    for area in ["IT", "ANT", "ECII&III", "DG", "CA3", "CA1", "Mhdg"] {
        assert!(
            n.activity(area).unwrap().iter().any(|&x| x > 0.0),
            "{area} is active"
        );
    }
}

fn err(toml: &str) -> String {
    NetworkDescription::from_toml(toml).unwrap_err().field
}

#[test]
fn gains_multiply_the_input_and_are_checked() {
    let toml = |gain: f32| {
        format!(
            "[[areas]]\nname = \"X\"\nrows = 1\ncols = 1\nrole = \"input\"\n\
             [[areas]]\nname = \"H\"\nrows = 1\ncols = 1\n\
             [[projections]]\nfrom = \"X\"\nto = \"H\"\ntopology = {{ type = \"nontopo\" }}\n\
             probability = 1\nstrength = 0.2\ngain = {gain}\n"
        )
    };
    let mut n = net(&toml(3.0));
    n.set_input("X", &[1.0]).unwrap();
    n.cycle();
    assert!(close(n.activity("H").unwrap()[0], 0.6f64.tanh()));
    assert_eq!(err(&toml(-1.0)), "projections[0].gain");
}

#[test]
fn bad_descriptions_name_the_field() {
    let area = "[[areas]]\nname = \"A\"\nrows = 2\ncols = 2\n";
    let proj = |body: &str| format!("{area}[[projections]]\n{body}");
    let ok = "from = \"A\"\nto = \"A\"\ntopology = { type = \"nontopo\" }\nprobability = 0.5\nstrength = 0.1\n";
    assert!(NetworkDescription::from_toml(&proj(ok)).is_ok());
    assert_eq!(
        err(&proj(&ok.replace("to = \"A\"", "to = \"CA9\""))),
        "projections[0].to"
    );
    assert_eq!(
        err(&proj(&ok.replace("from = \"A\"", "from = \"B\""))),
        "projections[0].from"
    );
    assert_eq!(
        err(&proj(&ok.replace("0.5", "1.5"))),
        "projections[0].probability"
    );
    assert_eq!(
        err(&proj(&ok.replace("0.5", "-0.1"))),
        "projections[0].probability"
    );
    assert_eq!(
        err(&proj(&ok.replace("0.1", "-0.1"))),
        "projections[0].strength"
    );
    let donut = ok.replace(
        "{ type = \"nontopo\" }",
        "{ type = \"doughnut\", r1 = 3, r2 = 2 }",
    );
    assert_eq!(err(&proj(&donut)), "projections[0].topology.r2");
    let rect = ok.replace(
        "{ type = \"nontopo\" }",
        "{ type = \"rectangular\", h = 0, w = 2 }",
    );
    assert_eq!(err(&proj(&rect)), "projections[0].topology.h");
    let bcm = format!("{ok}plasticity = {{ rule = \"bcm\", eta = -1 }}\n");
    assert_eq!(err(&proj(&bcm)), "projections[0].plasticity.eta");
    assert_eq!(err(&area.replace("rows = 2", "rows = 0")), "areas[0].rows");
    assert_eq!(err(&area.replace("cols = 2", "cols = 0")), "areas[0].cols");
    assert_eq!(err(&format!("{area}{area}")), "areas[1].name");
    // Type errors and unknown fields come from the parser with their path.
    assert_eq!(
        err(&area.replace("rows = 2", "rows = \"x\"")),
        "areas[0].rows"
    );
    assert_eq!(err(&area.replace("rows = 2", "rows = -2")), "areas[0].rows");
    assert_eq!(err(&format!("{area}colour = 1\n")), "areas[0].colour");
    assert_eq!(
        err("value_area = \"S\"\n[[areas]]\nname = \"A\"\nrows = 1\ncols = 1\n"),
        "value_area"
    );
    let e = NetworkDescription::from_toml(&proj(&ok.replace("0.5", "2"))).unwrap_err();
    assert!(
        e.to_string().starts_with("projections[0].probability: "),
        "{e}"
    );
}

#[test]
fn network_misuse_names_the_area() {
    let mut n = net(HAND);
    assert_eq!(
        n.set_input("Z", &[1.0]),
        Err(NetworkError::UnknownArea("Z".into()))
    );
    assert_eq!(
        n.set_input("B", &[1.0]),
        Err(NetworkError::NotInput("B".into()))
    );
    assert_eq!(
        n.set_input("A", &[1.0]),
        Err(NetworkError::Length {
            area: "A".into(),
            expected: 2,
            got: 1
        })
    );
    assert!(n.activity("Z").is_err());
}

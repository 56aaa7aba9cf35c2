//! `HippocampusBrain` (paper 003's nervous system) and `RateNetwork` (its rate-coded
//! engine on any description), for Python.

use animat_brain::hippocampus::{Decision, HippocampusBrain as Rust, HippocampusParams};
use animat_brain::rate::{Network, NetworkDescription, Reward};
use animat_brain::Image;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray3, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::{Error, Result};
use crate::shared::{saved_brain, Shared};

/// A network description from `network=`: None (the paper's Tables A1–A3), TOML text
/// (a str holding a newline or "=", or starting with "["), or a path to a TOML file.
pub(crate) fn description(network: Option<&Bound<'_, PyAny>>) -> PyResult<NetworkDescription> {
    let Some(obj) = network else {
        return Ok(NetworkDescription::paper003());
    };
    let text = match obj.extract::<String>() {
        Ok(s) if s.contains('\n') || s.contains('=') || s.trim_start().starts_with('[') => s,
        _ => {
            let path: std::path::PathBuf = obj.extract().map_err(|_| {
                Error::parameter("network", "must be TOML text or a path to a TOML file")
            })?;
            std::fs::read_to_string(&path).map_err(|e| {
                Error::parameter(
                    "network",
                    format!(
                        "must be TOML text or a path to a TOML file; {:?}: {e}",
                        path.display().to_string()
                    ),
                )
            })?
        }
    };
    NetworkDescription::from_toml(&text).map_err(|e| {
        // The whole text (a syntax error, no areas) is `network` itself.
        let field = match e.field.trim_matches('.') {
            "" => "network".to_string(),
            f if f.starts_with('(') => "network".to_string(),
            f => format!("network.{f}"),
        };
        Error::parameter(field, e.message).into()
    })
}

/// A camera image: a (rows, columns, 3) uint8 array, as `Senses.panorama`.
fn image(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<Image> {
    let arr: PyReadonlyArray3<'_, u8> = obj
        .extract()
        .map_err(|_| Error::parameter(field, "must be a (rows, columns, 3) uint8 array"))?;
    let shape = arr.shape();
    if shape[2] != 3 || shape[0] == 0 || shape[1] == 0 {
        return Err(Error::parameter(
            field,
            format!("must be (rows, columns, 3) with rows, columns > 0, got {shape:?}"),
        )
        .into());
    }
    let (rows, columns) = (shape[0], shape[1]);
    let pixels = arr.as_array().iter().copied().collect();
    Ok(Image {
        rows,
        columns,
        pixels,
        depth: vec![f32::INFINITY; columns],
        hit: vec![-1; columns],
    })
}

pub(crate) fn reward_of(reward: Option<&str>) -> Result<Reward> {
    match reward {
        None | Some("none") => Ok(Reward::None),
        Some("positive") => Ok(Reward::Positive),
        Some("negative") => Ok(Reward::Negative),
        Some(r) => Err(Error::parameter(
            "reward",
            format!("must be None, \"none\", \"positive\" or \"negative\", got {r:?}"),
        )),
    }
}

pub(crate) fn activity<'py>(
    py: Python<'py>,
    net: &Network,
    area: &str,
) -> PyResult<Bound<'py, PyArray2<f32>>> {
    let i = net
        .area_index(area)
        .map_err(|e| Error::parameter("area", e.to_string()))?;
    let a = &net.areas()[i];
    let arr = Array2::from_shape_vec((a.shape.rows, a.shape.cols), a.activity.clone())
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    Ok(arr.into_pyarray(py))
}

/// The weights of the first projection `source` → `target` as a dense (post, pre)
/// matrix (0 where no synapse).
pub(crate) fn weights<'py>(
    py: Python<'py>,
    net: &Network,
    source: &str,
    target: &str,
) -> PyResult<Bound<'py, PyArray2<f32>>> {
    fn e(f: &'static str) -> impl Fn(animat_brain::rate::NetworkError) -> Error {
        move |err| Error::parameter(f, err.to_string())
    }
    net.area_index(source).map_err(e("source"))?;
    net.area_index(target).map_err(e("target"))?;
    let k = net
        .projection_index(source, target)
        .map_err(e("source"))?
        .ok_or_else(|| {
            Error::parameter("target", format!("no projection {source:?} → {target:?}"))
        })?;
    let p = &net.projections()[k];
    let (post, pre) = (
        net.areas()[p.to].shape.len(),
        net.areas()[p.from].shape.len(),
    );
    let mut m = Array2::<f32>::zeros((post, pre));
    for i in 0..post {
        let r = p.synapses.range(i);
        for (&j, &w) in p.synapses.pre[r.clone()].iter().zip(&p.synapses.weight[r]) {
            m[[i, j as usize]] = w;
        }
    }
    Ok(m.into_pyarray(py))
}

/// Paper 003's nervous system (Huang, Tang & Tian 2014): HMAX and colour vision, HD
/// cells, the rate-coded hippocampus of Tables A1–A3, Mhdg and its readout. It
/// perceives (`view`), decides (`decide`) and learns (`reward`); the experiment drives
/// the robot.
///
/// Every other parameter is a keyword nested as `params` lists them: `prototypes` (HMAX
/// prototypes, at most V1shape's units, sampled in equal shares from the first
/// `prototype_views` images), `reset_per_view`, `shape_contrast`, `hmax={"s1": {...},
/// "c1": {...}, "s2": {...}, "colour": {...}}`, `readout={"width": ..., "iterations":
/// ...}`.
///
/// Args:
///     seed: The network's wiring and the prototypes' sampling; None means 0.
///     network: The network description: None (the paper's, `paper003_network()`),
///         TOML text, or a path to a TOML file.
///     **params: The parameters above, nested.
///
/// Raises:
///     ParameterError: On an unknown keyword, a value out of its range or an invalid
///         network description, naming its path.
#[pyclass(frozen, module = "animat._animat")]
pub struct HippocampusBrain {
    pub(crate) inner: Shared<Rust>,
}

saved_brain!(HippocampusBrain, Rust, "HippocampusBrain");

/// A decision as a dict (decoded: degrees or None, choice: view index, heading:
/// degrees, mhdg: the summed Mhdg).
fn decision<'py>(py: Python<'py>, d: &Decision) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("decoded", d.decoded)?;
    out.set_item("choice", d.choice)?;
    out.set_item("heading", d.heading)?;
    out.set_item("mhdg", d.mhdg.clone().into_pyarray(py))?;
    Ok(out)
}

/// The defaults for a brain on `desc`: the readout has Mhdg's units.
fn defaults(desc: &NetworkDescription) -> HippocampusParams {
    let mut p = HippocampusParams::default();
    if let Some(a) = desc.area_index("Mhdg") {
        p.readout.n = desc.areas[a].shape().len();
    }
    p
}

#[pymethods]
impl HippocampusBrain {
    /// `network`: the description (None = the paper's; TOML text; or a path). Every
    /// other parameter is a keyword nested as `HippocampusParams` is (`brain.params`
    /// lists them): `prototypes` HMAX prototypes (at most V1shape's units), sampled in
    /// equal shares from the first `prototype_views` images; `reset_per_view` silences
    /// the network before each view; `shape_contrast` contrast-normalises C2 onto
    /// V1shape; `hmax={"s1": {...}, "c1": {...}, "s2": {...}, "colour": {...}}`;
    /// `readout={"width": ..., "iterations": ...}` (its `n` is Mhdg's units);
    /// `platform_zone` (the zone index of the hidden platform, the reward);
    /// `drive={"speed": ..., "centre_offset": ..., "avoid": {"escape": ...}, ...}`
    /// (Algorithm 1's motor part).
    #[new]
    #[pyo3(signature = (*, seed = None, network = None, **params))]
    fn new(
        seed: Option<&Bound<'_, PyAny>>,
        network: Option<&Bound<'_, PyAny>>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let desc = description(network)?;
        let mut defaults = defaults(&desc);
        if let Some(s) = seed {
            defaults.seed = crate::convert::seed(s, "seed")?;
        }
        let p = crate::params::from_kwargs(&defaults, params)?;
        Ok(Self::wrap(Rust::new(p, &desc).map_err(Error::from)?))
    }

    /// One view: perceive `image` ((rows, columns, 3) uint8) at `compass` (rad), run
    /// 13 cycles with BCM learning (none if not `learn`: a probe), add Mhdg to the
    /// decision's sum.
    #[pyo3(signature = (image, compass, *, learn = true))]
    fn view(
        &self,
        image: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::compass)] compass: f64,
        #[pyo3(from_py_with = crate::args::learn)] learn: bool,
    ) -> PyResult<()> {
        let img = self::image(image, "image")?;
        Ok(self
            .inner
            .with(|b| b.view(&img, compass, learn).map_err(Error::from))?)
    }

    /// Decodes the summed Mhdg and chooses among the views since the last decision:
    /// a dict (decoded: degrees or None, choice: view index, heading: degrees, mhdg:
    /// the summed Mhdg), or None when nothing was viewed. Clears the sum.
    fn decide<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(d) = self.inner.with(|b| Ok(b.decide()))? else {
            return Ok(None);
        };
        Ok(Some(decision(py, &d)?))
    }

    /// The trial under way (or just finished) in `simulate`: a dict with `phase`
    /// (`start`, `to_intersection`, `to_centre`, `turn_to_look`, `look`,
    /// `turn_to_goal`, `to_arm_end`, `reward`, `close_view`, `done`), `probe`, `steps`,
    /// `heading` (the arm's direction held from the start, degrees), `looks` (front,
    /// left, right, degrees), `decision` (as `decide` returns it, or None), `target` (the
    /// arm driven to, degrees), `found` (the platform at its end, or None) and
    /// `decision_ms` (wall time of the three views and the decision).
    fn trial<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let b = self.lock()?;
        let t = b.trial();
        let out = PyDict::new(py);
        out.set_item("phase", t.phase.name())?;
        out.set_item("probe", t.probe)?;
        out.set_item("steps", t.steps)?;
        out.set_item("heading", t.heading)?;
        out.set_item("looks", t.looks.clone())?;
        match &t.decision {
            Some(d) => out.set_item("decision", decision(py, d)?)?,
            None => out.set_item("decision", py.None())?,
        }
        out.set_item("target", t.target)?;
        out.set_item("found", t.found)?;
        out.set_item("decision_ms", t.decision_ms.0)?;
        Ok(out)
    }

    /// Starts a probe episode (after a reset): turn round, drive to the end of the arm
    /// and look there without learning (the close view of Figs. 6–8); `activity("CA1")`
    /// afterwards is its CA1 pattern.
    fn begin_probe(&self) -> Result<()> {
        self.inner.with(|b| {
            b.begin_probe();
            Ok(())
        })
    }

    /// At the end of the chosen arm: perceive `image` at `compass`, then 13 cycles of
    /// BCM + TD learning with a positive reward if `found`, else a negative one.
    fn reward(
        &self,
        image: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::compass)] compass: f64,
        #[pyo3(from_py_with = crate::args::found)] found: bool,
    ) -> PyResult<()> {
        let img = self::image(image, "image")?;
        Ok(self
            .inner
            .with(|b| b.reward(&img, compass, found).map_err(Error::from))?)
    }

    /// The activity of an area, shaped (rows, columns).
    fn activity<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::area)] area: String,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        activity(py, self.lock()?.network(), &area)
    }

    /// The weights `source` → `target` as a dense (post, pre) matrix.
    fn weights<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = crate::args::source)] source: String,
        #[pyo3(from_py_with = crate::args::target)] target: String,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        weights(py, self.lock()?.network(), &source, &target)
    }

    /// The area names, in the description's order.
    #[getter]
    fn area_names(&self) -> Result<Vec<String>> {
        Ok(self
            .lock()?
            .network()
            .areas()
            .iter()
            .map(|a| a.name.clone())
            .collect())
    }

    /// The last C2 responses (one per prototype).
    #[getter]
    fn c2<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f32>>> {
        Ok(self.lock()?.hmax().c2().to_vec().into_pyarray(py))
    }

    /// The last colour channels (R, G, B, Y over a grid).
    #[getter]
    fn colour<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f32>>> {
        Ok(self.lock()?.hmax().colour().to_vec().into_pyarray(py))
    }

    /// Σ Mhdg over the views since the last decision.
    #[getter]
    fn mhdg_sum<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f32>>> {
        Ok(self.lock()?.mhdg_sum().to_vec().into_pyarray(py))
    }

    /// The last decoded direction (degrees), or None.
    #[getter]
    fn decoded(&self) -> Result<Option<f32>> {
        Ok(self.lock()?.decoded())
    }

    /// Number of HMAX prototypes sampled so far.
    #[getter]
    fn prototype_count(&self) -> Result<usize> {
        Ok(self.lock()?.hmax().prototypes().len())
    }

    /// Images perceived so far.
    #[getter]
    fn views_seen(&self) -> Result<usize> {
        Ok(self.lock()?.views_seen())
    }

    /// Areas of the network (including the input and theta areas).
    #[getter]
    fn area_count(&self) -> Result<usize> {
        Ok(self.lock()?.network().area_count())
    }

    /// Units over all areas.
    #[getter]
    fn neuron_count(&self) -> Result<usize> {
        Ok(self.lock()?.network().neuron_count())
    }

    /// Synapses over all projections.
    #[getter]
    fn synapse_count(&self) -> Result<usize> {
        Ok(self.lock()?.network().synapse_count())
    }

    /// Network cycles run so far.
    #[getter]
    fn cycle_count(&self) -> Result<u64> {
        Ok(self.lock()?.network().cycle_count())
    }

    /// Records the activity of `areas` after every network cycle and the images the
    /// trials look at (None: stop); read with `take_cycles` and `take_looks`.
    #[pyo3(signature = (areas))]
    fn set_recording(&self, areas: Option<Vec<String>>) -> Result<()> {
        self.inner
            .with(|b| b.set_recording(areas).map_err(Error::from))
    }

    /// The snapshots since the last call: a list of (cycle count, {area: activity
    /// shaped (rows, columns)}).
    fn take_cycles<'py>(&self, py: Python<'py>) -> PyResult<Vec<(u64, Bound<'py, PyDict>)>> {
        let mut b = self.lock()?;
        let names = b.recorded_areas().to_vec();
        let shapes: Vec<(usize, usize)> = names
            .iter()
            .map(|n| {
                let i = b.network().area_index(n).expect("checked");
                let s = b.network().areas()[i].shape;
                (s.rows, s.cols)
            })
            .collect();
        let mut out = Vec::new();
        for (cycle, frame) in b.take_cycles() {
            let d = PyDict::new(py);
            for ((name, shape), act) in names.iter().zip(&shapes).zip(frame) {
                let arr = Array2::from_shape_vec(*shape, act)
                    .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
                d.set_item(name, arr.into_pyarray(py))?;
            }
            out.push((cycle, d));
        }
        Ok(out)
    }

    /// The images looked at in trials since the last call (while recording): a list
    /// of dicts with `what` (`look forward`, `look left`, `look right`, `arm end
    /// (reward)`, `close view (probe)`), `heading` (degrees), `cycle` (the network's
    /// cycle count before its cycles), `image` ((rows, columns, 3) uint8) and `c2`.
    fn take_looks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let looks = self.lock()?.take_looks();
        let out = PyList::empty(py);
        for l in looks {
            let d = PyDict::new(py);
            d.set_item("what", l.what)?;
            d.set_item("heading", l.heading)?;
            d.set_item("cycle", l.cycle)?;
            let img = Array3::from_shape_vec((l.image.rows, l.image.columns, 3), l.image.pixels)
                .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
            d.set_item("image", img.into_pyarray(py))?;
            d.set_item("c2", l.c2.into_pyarray(py))?;
            out.append(d)?;
        }
        Ok(out)
    }

    fn __repr__(&self) -> String {
        match self.inner.peek() {
            Some(b) => format!(
                "HippocampusBrain(areas={}, neurons={}, synapses={}, prototypes={})",
                b.network().area_count(),
                b.network().neuron_count(),
                b.network().synapse_count(),
                b.hmax().prototypes().len()
            ),
            None => "HippocampusBrain(<busy>)".into(),
        }
    }
}

//! One genesis per specimen in a study. Runs that differ only in their test (normal
//! stress, loading, shear velocity) share a specimen spec, and the genesis is most of a
//! run's cost (three quarters of a 2.5 mm draft run on the JRC 10–12 profile). The first
//! run that needs a specimen builds it and keeps it in memory and in
//! `DIR/specimens/`; the others, in this process or after a restart, mount a copy.
//!
//! Reuse does not change a number: genesis is a pure function of its spec, a clone is
//! exact, and the stored copy round-trips f64 exactly (serde_json `float_roundtrip`).
//! `tests/library/study_resume.rs` checks a shared-specimen run against one built alone.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use serde::{Deserialize, Serialize};

use crate::checkpoint;
use crate::output;
use crate::specimens::{self, Specimen, SpecimenSpec};

/// The envelope's name for these files (`checkpoint::encode`).
const KIND: &str = "stored specimen";

pub const DIR: &str = "specimens";

type Cell = Arc<OnceLock<Result<Arc<Specimen>, String>>>;

pub struct SpecimenStore {
    dir: PathBuf,
    /// Each specimen and the runs still to mount it (`expect`): the last one lets it go,
    /// so a study of large specimens holds in memory only those still needed.
    cells: Mutex<HashMap<String, (Cell, usize)>>,
    built: AtomicUsize,
    loaded: AtomicUsize,
    /// Specimens that differ only in their smooth-joint properties are one specimen.
    joint_blind: bool,
}

/// The file: the full spec beside the specimen, so a name clash can never mount the
/// wrong one.
#[derive(Serialize, Deserialize)]
struct Stored {
    engine: String,
    spec: SpecimenSpec,
    specimen: Specimen,
    /// The builder's genesis time (s), which the specimen's state leaves out.
    #[serde(default)]
    genesis_seconds: f64,
}

fn engine() -> String {
    format!("shearbox {}", env!("CARGO_PKG_VERSION"))
}

/// File stem for a spec: readable prefix plus a 64-bit FNV-1a hash of the whole spec.
pub fn key(spec: &SpecimenSpec) -> String {
    let text = serde_json::to_string(spec).unwrap_or_default();
    let h = crate::rng::fnv1a64(text.as_bytes());
    format!(
        "{}-{}-seed{}-{h:016x}",
        spec.profile.name,
        spec.method.name(),
        spec.seed
    )
}

impl SpecimenStore {
    pub fn new(study_dir: &Path) -> Self {
        SpecimenStore {
            dir: study_dir.join(DIR),
            cells: Mutex::new(HashMap::new()),
            built: AtomicUsize::new(0),
            loaded: AtomicUsize::new(0),
            joint_blind: false,
        }
    }

    /// A store for runs that vary only the smooth joint's properties over shear box
    /// genesis specimens (a joint calibration). Their genesis never steps with those
    /// properties (the blocks are built apart, and a test replaces them at mount:
    /// `labs::common::loaded_specimen`), so one genesis serves every iteration. Not for
    /// the one-assembly method, whose genesis relaxes with the joint installed.
    pub fn joint_blind(dir: &Path) -> Self {
        SpecimenStore {
            joint_blind: true,
            ..SpecimenStore::new(dir)
        }
    }

    /// The spec a specimen is built from and keyed by.
    fn canonical(&self, spec: &SpecimenSpec) -> SpecimenSpec {
        let mut spec = spec.clone();
        if self.joint_blind {
            // Any fixed values serve as the key; the first calibration's are the ones
            // stored specimens were keyed with.
            let (kn, ks, mu) = crate::scene::joint_defaults::CALIBRATIONS[0].values();
            spec.smooth_joint = crate::laws::SmoothJointProps {
                radius_multiplier: spec.smooth_joint.radius_multiplier,
                spin: spec.smooth_joint.spin,
                ..crate::laws::SmoothJointProps::from_mpa_per_mm(kn, ks, mu)
            };
        }
        spec
    }

    /// Announces one more run that will mount the specimen of `spec`.
    pub fn expect(&self, spec: &SpecimenSpec) {
        let spec = self.canonical(spec);
        self.cells.lock().unwrap().entry(key(&spec)).or_default().1 += 1;
    }

    /// A copy of the specimen for `spec`: built once, whoever asks first; others asking
    /// meanwhile wait for it rather than build it again.
    pub fn get(&self, spec: &SpecimenSpec) -> Result<Specimen, String> {
        let spec = &self.canonical(spec);
        let key = key(spec);
        let cell = self
            .cells
            .lock()
            .unwrap()
            .entry(key.clone())
            .or_default()
            .0
            .clone();
        let built = cell.get_or_init(|| self.load_or_build(&key, spec).map(Arc::new));
        let copy = built.as_ref().map(|s| (**s).clone()).map_err(Clone::clone);
        let mut cells = self.cells.lock().unwrap();
        // Only a specimen whose runs were announced is let go, after the last of them.
        if let Some((_, uses)) = cells.get_mut(&key)
            && *uses > 0
        {
            *uses -= 1;
            if *uses == 0 {
                cells.remove(&key);
            }
        }
        copy
    }

    fn load_or_build(&self, key: &str, spec: &SpecimenSpec) -> Result<Specimen, String> {
        let path = self.dir.join(format!("{key}.json"));
        // A stored specimen is used only if whole (format, checksum), of this very spec and
        // engine, and a state the step can run (`Simulation::validate`); any other is
        // built again, which costs time and never a wrong number.
        if let Ok(text) = std::fs::read_to_string(&path)
            && let Ok(loaded) = checkpoint::decode::<Stored>(KIND, &text)
            && loaded.checksum_verified
            && loaded.state.spec == *spec
            && loaded.state.engine == engine()
            && loaded.state.specimen.sim.validate().is_ok()
        {
            self.loaded.fetch_add(1, Ordering::Relaxed);
            let mut specimen = loaded.state.specimen;
            specimen.genesis_seconds = loaded.state.genesis_seconds;
            return Ok(specimen);
        }
        self.built.fetch_add(1, Ordering::Relaxed);
        let specimen = specimens::build(spec).map_err(|e| format!("specimen: {e}"))?;
        std::fs::create_dir_all(&self.dir).map_err(|e| format!("{}: {e}", self.dir.display()))?;
        let stored = Stored {
            engine: engine(),
            spec: spec.clone(),
            genesis_seconds: specimen.genesis_seconds,
            specimen,
        };
        let text = checkpoint::encode(KIND, key, &stored)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        output::atomic_write(&path, text.as_bytes()).map_err(|e| e.to_string())?;
        Ok(stored.specimen)
    }

    /// Whether the specimen of `spec` is built in this process or stored in the folder
    /// (by an earlier call or another process): a run that mounts it skips the genesis.
    pub fn is_ready(&self, spec: &SpecimenSpec) -> bool {
        let key = key(&self.canonical(spec));
        let built = self
            .cells
            .lock()
            .unwrap()
            .get(&key)
            .is_some_and(|c| matches!(c.0.get(), Some(Ok(_))));
        built || self.dir.join(format!("{key}.json")).exists()
    }

    /// (built, loaded from a file) so far.
    pub fn counts(&self) -> (usize, usize) {
        (
            self.built.load(Ordering::Relaxed),
            self.loaded.load(Ordering::Relaxed),
        )
    }

    /// Deletes the stored copy of the specimen of `spec` (once every run that mounts it
    /// has finished); none stored is not an error.
    pub fn remove(&self, spec: &SpecimenSpec) -> std::io::Result<()> {
        let path = self
            .dir
            .join(format!("{}.json", key(&self.canonical(spec))));
        match std::fs::remove_file(&path) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
            _ => Ok(()),
        }
    }

    /// Deletes the stored specimens (once every run that needs them has finished).
    pub fn clear(&self) -> std::io::Result<()> {
        match std::fs::remove_dir_all(&self.dir) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
            _ => Ok(()),
        }
    }
}

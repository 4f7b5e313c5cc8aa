//! The one interface every laboratory test implements (uniaxial, Brazilian, biaxial,
//! normal deformability, direct shear): a test is prepared whole (sample, platens,
//! confinement), then `advance` loads it a bounded number of steps at a time and keeps its
//! records. Whoever drives it (a batch run, the workbench's worker, a study) decides when
//! to report, pause, checkpoint or stop between two calls, so every test gets them alike.
//! A test is plain serde state: written out between two calls and read back, it continues
//! exactly as one that never stopped.

use serde::{Deserialize, Serialize};

use super::biaxial::{BiaxialResult, BiaxialSpec, BiaxialTest};
use super::brazilian::{BrazilianResult, BrazilianSpec, BrazilianTest};
use super::common::{LabError, Observer, Progress};
use super::uniaxial::{UniaxialResult, UniaxialSpec, UniaxialTest};
use crate::Simulation;

pub trait Lab {
    /// The summary with the records, as the test's `run` function returns it.
    type Result: Serialize;

    /// Loads the test by whole records until at least one more record is taken and at
    /// least `max_steps` steps have passed, or the test ends; returns whether it has ended.
    /// `advance(0)` takes exactly one record. A record's steps never depend on
    /// `max_steps`, so the numbers are the same however the calls are cut.
    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError>;

    /// Whether `advance` has said the test ended.
    fn finished(&self) -> bool;

    /// Where the test stands: after the last record, or before the first.
    fn progress(&self) -> Progress;

    fn simulation(&self) -> &Simulation;

    /// The result from the records so far (the final result once `advance` said so).
    fn result(&self) -> Self::Result;
}

/// The body of `Lab::advance` for a test whose records are fixed blocks of steps taken by
/// its `record` method, with `sim`, `finished` and `wall_seconds` fields.
macro_rules! advance_by_records {
    ($test:expr, $max_steps:expr) => {{
        let (t0, start) = (std::time::Instant::now(), $test.sim.steps);
        while !$test.finished {
            $test.record()?;
            if $test.sim.steps - start >= $max_steps {
                break;
            }
        }
        $test.wall_seconds += t0.elapsed().as_secs_f64();
        Ok($test.finished)
    }};
}
pub(crate) use advance_by_records;

/// Runs a test to its end, reporting every record to the observer, which may stop it.
pub fn drive<L: Lab>(lab: &mut L, obs: &mut dyn Observer) -> Result<L::Result, LabError> {
    loop {
        let done = lab.advance(0)?;
        let p = lab.progress();
        if !obs.progress(lab.simulation(), &p) {
            return Err(LabError::Stopped { at: p.phase });
        }
        if done {
            return Ok(lab.result());
        }
    }
}

/// A result that carries its records: they go to `curve.csv`, the rest to `summary.json`.
pub trait LabResult: Serialize + Clone {
    type Record: Serialize + Default;
    fn records(&self) -> &[Self::Record];
    /// The same result with its records left out, for the summary.
    fn without_records(&self) -> Self;
}

macro_rules! lab_result {
    ($result:ty, $record:ty) => {
        impl LabResult for $result {
            type Record = $record;
            fn records(&self) -> &[$record] {
                &self.records
            }
            fn without_records(&self) -> Self {
                Self {
                    records: Vec::new(),
                    ..self.clone()
                }
            }
        }
    };
}

lab_result!(UniaxialResult, super::uniaxial::UniaxialRecord);
lab_result!(BrazilianResult, super::brazilian::BrazilianRecord);
lab_result!(BiaxialResult, super::biaxial::BiaxialRecord);
lab_result!(
    super::normal_deformability::NormalDeformabilityResult,
    super::normal_deformability::NormalRecord
);

/// The laboratory tests a user runs on their own (`shearbox lab`, the workbench's home
/// screen); the normal deformability test runs inside `calibrate-joint`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LabKind {
    Uniaxial,
    Brazilian,
    Biaxial,
}

impl LabKind {
    pub const ALL: [LabKind; 3] = [LabKind::Uniaxial, LabKind::Brazilian, LabKind::Biaxial];

    /// Short name of the kind on the command line, in folder names and summaries.
    pub fn slug(self) -> &'static str {
        match self {
            LabKind::Uniaxial => "uniaxial",
            LabKind::Brazilian => "brazilian",
            LabKind::Biaxial => "biaxial",
        }
    }

    pub fn from_slug(s: &str) -> Option<LabKind> {
        LabKind::ALL.into_iter().find(|k| k.slug() == s)
    }
}

/// A laboratory test's spec, ready to run; `spec.json` of its folder.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "test", rename_all = "lowercase")]
pub enum LabSpec {
    Uniaxial(UniaxialSpec),
    Brazilian(BrazilianSpec),
    Biaxial(BiaxialSpec),
}

/// A finished laboratory test's result, of whichever kind.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum LabOutcome {
    Uniaxial(UniaxialResult),
    Brazilian(BrazilianResult),
    Biaxial(BiaxialResult),
}

impl LabSpec {
    pub fn kind(&self) -> LabKind {
        match self {
            LabSpec::Uniaxial(_) => LabKind::Uniaxial,
            LabSpec::Brazilian(_) => LabKind::Brazilian,
            LabSpec::Biaxial(_) => LabKind::Biaxial,
        }
    }

    pub fn platen_velocity_m_s(&self) -> f64 {
        match self {
            LabSpec::Uniaxial(s) => s.platen_velocity_m_s,
            LabSpec::Biaxial(s) => s.base.platen_velocity_m_s,
            LabSpec::Brazilian(s) => s.platen_velocity_m_s,
        }
    }

    /// Every field in its range, checked before any work (`labs::fields`).
    pub fn validate(&self) -> Result<(), LabError> {
        match self {
            LabSpec::Uniaxial(s) => s.validate(),
            LabSpec::Biaxial(s) => s.validate(),
            LabSpec::Brazilian(s) => s.validate(),
        }
    }

    /// Prepares the test and drives it to its end, reporting every record.
    pub fn run(&self, obs: &mut dyn Observer) -> Result<LabOutcome, LabError> {
        drive(&mut LabTest::prepare(self)?, obs)
    }
}

/// A lab test under way, written on a stop and every few minutes, removed at its end.
pub const CHECKPOINT: &str = "checkpoint.json";

/// The checkpoint envelope's kind for lab tests (`shearbox::checkpoint`).
pub const CHECKPOINT_KIND: &str = "lab test checkpoint";

/// The run id a lab checkpoint carries: a digest of its spec, so a checkpoint is only ever
/// continued by the arguments that started it.
pub fn spec_id(spec: &LabSpec) -> String {
    let text = serde_json::to_string(spec).unwrap_or_default();
    format!("lab-{:016x}", crate::rng::fnv1a64(text.as_bytes()))
}

/// A laboratory test under way, of whichever kind: what a batch run checkpoints.
#[derive(Serialize, Deserialize)]
#[serde(tag = "test", rename_all = "lowercase")]
pub enum LabTest {
    Uniaxial(UniaxialTest),
    Brazilian(BrazilianTest),
    Biaxial(BiaxialTest),
}

macro_rules! each_test {
    ($self:expr, $t:ident => $body:expr) => {
        match $self {
            LabTest::Uniaxial($t) => $body,
            LabTest::Brazilian($t) => $body,
            LabTest::Biaxial($t) => $body,
        }
    };
}

impl LabTest {
    pub fn prepare(spec: &LabSpec) -> Result<LabTest, LabError> {
        Ok(match spec {
            LabSpec::Uniaxial(s) => LabTest::Uniaxial(UniaxialTest::prepare(s)?),
            LabSpec::Brazilian(s) => LabTest::Brazilian(BrazilianTest::prepare(s)?),
            LabSpec::Biaxial(s) => LabTest::Biaxial(BiaxialTest::prepare(s)?),
        })
    }

    pub fn spec(&self) -> LabSpec {
        match self {
            LabTest::Uniaxial(t) => LabSpec::Uniaxial(t.spec.clone()),
            LabTest::Brazilian(t) => LabSpec::Brazilian(t.spec.clone()),
            LabTest::Biaxial(t) => LabSpec::Biaxial(t.spec.clone()),
        }
    }
}

impl Lab for LabTest {
    type Result = LabOutcome;

    fn advance(&mut self, max_steps: u64) -> Result<bool, LabError> {
        each_test!(self, t => t.advance(max_steps))
    }

    fn finished(&self) -> bool {
        each_test!(self, t => t.finished())
    }

    fn progress(&self) -> Progress {
        each_test!(self, t => t.progress())
    }

    fn simulation(&self) -> &Simulation {
        each_test!(self, t => t.simulation())
    }

    fn result(&self) -> LabOutcome {
        match self {
            LabTest::Uniaxial(t) => LabOutcome::Uniaxial(t.result()),
            LabTest::Brazilian(t) => LabOutcome::Brazilian(t.result()),
            LabTest::Biaxial(t) => LabOutcome::Biaxial(t.result()),
        }
    }
}

impl LabOutcome {
    pub fn kind(&self) -> LabKind {
        match self {
            LabOutcome::Uniaxial(_) => LabKind::Uniaxial,
            LabOutcome::Brazilian(_) => LabKind::Brazilian,
            LabOutcome::Biaxial(_) => LabKind::Biaxial,
        }
    }
}

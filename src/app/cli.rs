//! The command line (clap derive).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

#[derive(Parser, Debug)]
#[command(
    name = "shearbox",
    version,
    about = "Numerical direct shear tests on rock joints (2D bonded-particle DEM)"
)]
pub struct Cli {
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long, global = true)]
    pub threads: Option<usize>,
    /// Without a command, the terminal workbench opens on its home screen.
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the embedded scenes, one per line, the name first; `--show NAME` prints one
    /// (or a scene file, with every default filled in) as TOML to start a scene from.
    Presets(PresetsArgs),
    /// Run a direct shear test: an embedded preset by name or a TOML scene file, live in
    /// the terminal workbench (or headless with --batch).
    Run(RunArgs),
    /// Continue an interrupted batch run from its checkpoint.
    Resume(ResumeArgs),
    /// Run a laboratory test on a generated sample (batch): uniaxial, brazilian, biaxial.
    Lab(LabArgs),
    /// Calibrate the micro-properties against UCS, E and ν by repeated uniaxial tests.
    Calibrate(CalibrateArgs),
    /// Calibrate the smooth joint against a sawn planar joint's normal and shear
    /// stiffness and friction angle (Table 3 of the study).
    CalibrateJoint(CalibrateJointArgs),
    /// Report the roughness (Z2, JRC) of the embedded profiles or of profile files.
    Profiles(ProfilesArgs),
    /// Measure speed and scaling (engine, figures).
    Bench(BenchArgs),
    /// Run a validation study (profiles × methods × normal stresses × seeds) over the
    /// cores, resumably, and write its tables, figures and REPORT.md.
    Study(super::study::StudyArgs),
    /// Measure recorded direct shear histories by the summary's definitions (peak, peak
    /// dilation, residual, stiffness, friction angles; docs/measurements.md), one JSON
    /// line each.
    Measure(super::measure::MeasureArgs),
}

/// What `shearbox bench` measures.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum BenchPart {
    /// Dense packings, 1 and 2 threads.
    Engine,
    /// Model frames and plots.
    Render,
    /// Uniaxial tests of growing samples.
    Labs,
    /// The cost model (`labs::cost`) against a real direct shear test, phase by phase,
    /// and the bonded-over-packing rate ratio it uses.
    Cost,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct LabArgs {
    /// uniaxial, brazilian or biaxial.
    #[arg(value_parser = parse_lab_kind)]
    pub test: shearbox::labs::lab::LabKind,
    /// Embedded material name or a TOML file.
    #[arg(long, default_value = shearbox::assets::DEFAULT_MATERIAL)]
    pub material: String,
    /// Random seed of the sample's genesis (the same seed, the same sample).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Specimen width (uniaxial, biaxial) or disc diameter (brazilian), mm.
    #[arg(long)]
    pub width_mm: Option<f64>,
    /// Specimen height, mm (uniaxial, biaxial).
    #[arg(long)]
    pub height_mm: Option<f64>,
    /// Smallest particle diameter, mm (default: the study's 0.28; Brazilian discs: 0.28).
    #[arg(long)]
    pub dmin_mm: Option<f64>,
    /// Largest particle diameter, mm (default: the study's 0.42); at most 3 Dmin.
    #[arg(long)]
    pub dmax_mm: Option<f64>,
    /// Confining stress of the biaxial test, MPa.
    #[arg(long, default_value_t = 5.0)]
    pub confining_mpa: f64,
    /// Output folder for curve.csv and summary.json.
    #[arg(long)]
    pub out: PathBuf,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct CalibrateArgs {
    /// Starting micro-properties: embedded material name or TOML file.
    #[arg(long, default_value = shearbox::assets::TABLE1_MATERIAL)]
    pub material: String,
    #[arg(long, default_value_t = 27.4)]
    pub ucs_mpa: f64,
    #[arg(long, default_value_t = 4.2)]
    pub e_gpa: f64,
    #[arg(long, default_value_t = 0.2)]
    pub poisson: f64,
    /// Seeds per iteration.
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    #[arg(long, default_value_t = 8)]
    pub max_iterations: usize,
    /// Seeds of the final check (the study ran ten).
    #[arg(long, default_value_t = 10)]
    pub check_seeds: u64,
    /// First seed of the final check (seeds 1, 2, … calibrate; a check on other seeds
    /// tests the material on samples it was not fitted to)
    #[arg(long, default_value_t = 101)]
    pub check_first_seed: u64,
    /// Specimen width and height, mm (the study's 42 × 84 by default).
    #[arg(long, default_value_t = 42.0)]
    pub width_mm: f64,
    #[arg(long, default_value_t = 84.0)]
    pub height_mm: f64,
    /// Sample of the final check (the study's 42 × 84 mm by default).
    #[arg(long, default_value_t = 42.0)]
    pub check_width_mm: f64,
    #[arg(long, default_value_t = 84.0)]
    pub check_height_mm: f64,
    /// Only run the check on `--material` (no calibration).
    #[arg(long)]
    pub check_only: bool,
    /// Name of the calibrated material.
    #[arg(long, default_value = "hawkesbury")]
    pub name: String,
    /// Where to write the calibrated material (TOML) and the report beside it.
    #[arg(long)]
    pub out: PathBuf,
}

#[derive(Args, Debug)]
pub struct ProfilesArgs {
    /// Embedded profile names or CSV files; all embedded profiles when none is given.
    pub profiles: Vec<String>,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct BenchArgs {
    /// Particle counts of the dense packings.
    #[arg(long, value_delimiter = ',', default_value = "10000,40000,160000")]
    pub sizes: Vec<usize>,
    /// Steps per size are about this many particle-steps divided by the size.
    #[arg(long, default_value_t = 8_000_000)]
    pub work: u64,
    /// What to measure.
    #[arg(long, value_delimiter = ',', default_value = "engine,render")]
    pub what: Vec<BenchPart>,
    /// Thread counts of the engine bench.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub thread_counts: Vec<usize>,
    /// Which copies of the hot loops the engine bench times (`src/step/simd.rs`, the
    /// README's "Speed"): both side by side where the CPU has AVX2, or one.
    #[arg(long, value_enum, default_value_t = BenchCode::Both)]
    pub code: BenchCode,
    /// Rolling resistance μ_r on every contact of the engine bench's packings, in [0, 1]
    /// (docs/model.md, "Rolling resistance"); 0, the default, is the model without it.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rolling_friction: f64,
    /// Rounds of the engine bench, each every size, thread count and copy in turn; the
    /// ratios and speed-ups at the end are of the rounds' median times. On a shared
    /// machine whose load comes and goes, several rounds give a ratio one round cannot.
    #[arg(long, default_value_t = 1)]
    pub rounds: u32,
}

/// The copies of the hot loops `shearbox bench` times.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum BenchCode {
    /// Baseline x86-64 then AVX2 + FMA (where the CPU has it), side by side.
    Both,
    /// The baseline x86-64 copy only.
    Baseline,
    /// The AVX2 + FMA copy only (the baseline where the CPU lacks it).
    Wide,
}

#[derive(Args, Debug, Clone)]
#[command(allow_negative_numbers = true)]
pub struct RunArgs {
    /// Preset name (`shearbox presets`) or scene file.
    pub scene: String,
    /// Headless: no terminal interface, progress lines on stderr.
    #[arg(long)]
    pub batch: bool,
    /// Output folder (history.csv, summary.json, figures). Default: out/<scene name>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Normal stress, MPa.
    #[arg(long)]
    pub normal_stress: Option<f64>,
    /// Maximum shear displacement, mm.
    #[arg(long)]
    pub max_shear_mm: Option<f64>,
    /// Random seed of the specimen's genesis (the same seed, the same specimen).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Particle size and loading rate together: draft, standard or paper (default: the
    /// scene's own, `standard` for the presets).
    #[arg(long, long_help = quality_long_help())]
    pub quality: Option<String>,
    /// Write the figures (curves, model frames at the peak and the end).
    #[arg(long, conflicts_with = "no_figures")]
    pub figures: bool,
    /// Write no figures, even where the scene asks for them (the `default` preset does).
    #[arg(long)]
    pub no_figures: bool,
    /// Write `animation.gif` of the model through the shear: 40 frames, or one every
    /// `output.frame_every_mm` when the scene sets it (the same as `--set
    /// output.animation=true`).
    #[arg(long, conflicts_with = "no_figures")]
    pub animation: bool,
    /// Write a checkpoint every this many mm of shear.
    #[arg(long)]
    pub checkpoint_every: Option<f64>,
    /// Write VTK files for ParaView (the output folder's vtk/: particles, bonds, contacts,
    /// smooth joints, cracks, walls, and a .pvd time series of each) every this many mm of
    /// shear (0: none).
    #[arg(long, value_name = "MM")]
    pub vtk_every: Option<f64>,
    /// The joint's profile: an embedded name (`shearbox profiles`) or a CSV file (the same
    /// as `--set joint.profile=...`).
    #[arg(long)]
    pub profile: Option<String>,
    /// The joint method: bond-removal, smooth-joint or genesis (the same as `--set
    /// joint.method=...`).
    #[arg(long)]
    pub method: Option<String>,
    /// Set any scene field by its TOML path, e.g. `--set test.shear_velocity_m_s=0.1
    /// --set joint.profile=jrc8-10` (repeatable; applied before the flags above and checked
    /// like the file).
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
    /// The output folder holds another run (or this one's results): delete that run's
    /// files first and run here. Without it such a folder is refused.
    #[arg(long)]
    pub replace: bool,
    /// Batch: no progress lines, only warnings, errors and the final result line
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Args, Debug)]
pub struct PresetsArgs {
    /// Print this preset (or scene file) as a complete scene TOML instead of the list.
    #[arg(long, value_name = "SCENE")]
    pub show: Option<String>,
}

#[derive(Args, Debug)]
pub struct ResumeArgs {
    /// Output folder of the interrupted run (it holds checkpoint.json).
    pub dir: PathBuf,
    /// No progress lines, only warnings, errors and the final result line
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct CalibrateJointArgs {
    /// Particle size and rate of the planar specimens: draft, standard or paper.
    #[arg(long, default_value = "standard")]
    pub quality: String,
    /// Target system normal stiffness (MPa/mm), Table 3.
    #[arg(long, default_value_t = 28.77)]
    pub normal_stiffness: f64,
    /// Target system shear stiffness (MPa/mm), Table 3.
    #[arg(long, default_value_t = 6.42)]
    pub shear_stiffness: f64,
    /// Target friction angle of the planar joint (°), Table 3.
    #[arg(long, default_value_t = 37.62)]
    pub friction_angle: f64,
    /// Normal stresses of the planar direct shear tests (MPa).
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,5")]
    pub normal_stresses: Vec<f64>,
    /// Platen speed of the normal deformability test (the study: 0.01 m/s).
    #[arg(long, default_value_t = 0.01)]
    pub normal_velocity: f64,
    /// Shear displacement of each planar test (mm).
    #[arg(long, default_value_t = 2.0)]
    pub max_shear_mm: f64,
    /// The rock's UCS (MPa): the normal deformability test loads to half of it.
    #[arg(long, default_value_t = 27.4)]
    pub ucs_mpa: f64,
    /// The rock's Young's modulus (GPa): the blocks' share of the system compliance.
    #[arg(long, default_value_t = 4.2)]
    pub e_gpa: f64,
    #[arg(long, default_value_t = 6)]
    pub max_iterations: usize,
    /// Start from this smooth-joint normal stiffness (MPa/mm) instead of the scenes'
    /// default; with the two below, `--start-normal-stiffness 200 --start-shear-stiffness 50
    /// --start-friction 0.78` measures the study's own values in the first iteration
    #[arg(long)]
    pub start_normal_stiffness: Option<f64>,
    /// Start from this smooth-joint shear stiffness (MPa/mm)
    #[arg(long)]
    pub start_shear_stiffness: Option<f64>,
    /// Start from this smooth-joint friction coefficient
    #[arg(long)]
    pub start_friction: Option<f64>,
    /// Where to write the calibrated smooth-joint parameters (TOML lines for a scene's
    /// [joint] section).
    #[arg(long)]
    pub out: PathBuf,
    /// Folder that keeps every test of every iteration (run folders, checkpoints, the
    /// stored genesis), so a stopped calibration continues; default: OUT with the
    /// extension .runs
    #[arg(long)]
    pub work: Option<PathBuf>,
    /// Checkpoint each planar test every this many mm of shear
    #[arg(long, default_value_t = 0.1)]
    pub checkpoint_every_mm: f64,
}

fn parse_lab_kind(s: &str) -> Result<shearbox::labs::lab::LabKind, String> {
    use shearbox::labs::lab::LabKind;
    LabKind::from_slug(s).ok_or_else(|| {
        let names: Vec<&str> = LabKind::ALL.iter().map(|k| k.slug()).collect();
        format!("unknown test {s:?}; one of {}", names.join(", "))
    })
}

/// `--quality`'s long help: what each preset is and costs, and what the frontier measured.
pub fn quality_long_help() -> String {
    use shearbox::scene::Quality;
    use shearbox::study::frontier_presets::{committed_presets, preset_sentence};
    let mut m = String::from(
        "Particle size and loading rate together: draft, standard or paper (default: the scene's own, `standard` for the presets).\n\n\
         What each costs for the 100 × 40 mm specimen and 5 mm of shear: draft, 0.8–1.2 mm disks at 0.5 m/s, about 4 200 disks and 85 000 steps; standard, the study's rock size 0.28–0.42 mm at 0.2 m/s, about 34 000 disks and 570 000 steps; paper, the study's genesis size 0.14–0.21 mm at 0.1 m/s, about 137 000 disks and over two million steps. `run --batch` prints its estimate in minutes on this machine before any work (docs/cost.md).\n\n\
         Measured against the converged references (standard particles at 0.1 m/s, JRC 10–12 and a 25° saw-tooth at 1 and 4 MPa; `shearbox study frontier`, docs/frontier.md; the minutes at the references' fastest rate on a 2-core machine). Paper is finer than the references, so what it gains over them is their own error, which the frontier's `paper_fast` less `fast` estimates:",
    );
    // The committed frontier of this model revision (`study::frontier_presets`).
    match committed_presets() {
        Ok(rows) => {
            for q in Quality::ALL {
                m.push_str("\n  ");
                m.push_str(&preset_sentence(q, &rows));
            }
        }
        Err(e) => m.push_str(&format!("\n  (the frontier's table cannot be read: {e})")),
    }
    m
}

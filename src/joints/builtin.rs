//! The shipped profiles, embedded so that the binary works from any directory, and the
//! code that regenerates each file (tests/library/profiles_builtin.rs keeps the two identical).

use super::error::ProfileError;
use super::format::{parse_profile, to_csv};
use super::generate::{SawTooth, planar};
use super::jrc::{JRC_CLASSES, jrc_class};
use super::profile::Profile;
use super::roughness::{jrc_jang, jrc_tse_cruden, z2};

struct Builtin {
    name: &'static str,
    /// Path under `profiles/`.
    path: &'static str,
    text: &'static str,
}

macro_rules! builtin {
    ($name:literal, $path:literal) => {
        Builtin {
            name: $name,
            path: $path,
            text: include_str!(concat!("../../profiles/", $path)),
        }
    };
}

const BUILTINS: [Builtin; 14] = [
    builtin!("planar", "planar.csv"),
    builtin!("sawtooth15", "sawtooth/sawtooth15.csv"),
    builtin!("sawtooth25", "sawtooth/sawtooth25.csv"),
    builtin!("sawtooth35", "sawtooth/sawtooth35.csv"),
    builtin!("jrc0-2", "jrc/jrc0-2.csv"),
    builtin!("jrc2-4", "jrc/jrc2-4.csv"),
    builtin!("jrc4-6", "jrc/jrc4-6.csv"),
    builtin!("jrc6-8", "jrc/jrc6-8.csv"),
    builtin!("jrc8-10", "jrc/jrc8-10.csv"),
    builtin!("jrc10-12", "jrc/jrc10-12.csv"),
    builtin!("jrc12-14", "jrc/jrc12-14.csv"),
    builtin!("jrc14-16", "jrc/jrc14-16.csv"),
    builtin!("jrc16-18", "jrc/jrc16-18.csv"),
    builtin!("jrc18-20", "jrc/jrc18-20.csv"),
];

const NAMES: [&str; 14] = {
    let mut names = [""; 14];
    let mut i = 0;
    while i < BUILTINS.len() {
        names[i] = BUILTINS[i].name;
        i += 1;
    }
    names
};

fn find(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}

/// Names accepted by [`builtin`], in the order of the README's table.
pub fn builtin_names() -> &'static [&'static str] {
    &NAMES
}

/// A shipped profile by name (`planar`, `sawtooth15`, ..., `jrc18-20`).
pub fn builtin(name: &str) -> Option<Profile> {
    find(name).and_then(|b| parse_profile(b.text, b.path).ok())
}

/// The embedded file text of a shipped profile.
pub fn builtin_text(name: &str) -> Option<&'static str> {
    find(name).map(|b| b.text)
}

/// The path of a shipped profile's file under `profiles/`.
pub fn builtin_path(name: &str) -> Option<&'static str> {
    find(name).map(|b| b.path)
}

const REGEN_NOTE: &str = "written by shearbox::joints::builtin; regenerate with \
     SHEARBOX_REGEN_PROFILES=1 cargo test --no-default-features --test library profiles_builtin";

/// Regenerates a shipped profile and the notes of its file from the generators.
pub fn generate_builtin(name: &str) -> Option<Result<(Profile, Vec<String>), ProfileError>> {
    find(name)?;
    let result = match name {
        "planar" => planar(100.0, 0.5).map(|p| {
            let notes = vec!["flat joint: Z2 = 0, outside both JRC correlations".to_string()];
            (p, notes)
        }),
        _ if name.starts_with("sawtooth") => {
            let angle: f64 = name["sawtooth".len()..].parse().ok()?;
            let tooth = SawTooth::new(angle);
            tooth.generate().map(|p| {
                let tan = angle.to_radians().tan();
                let notes = vec![
                    format!(
                        "{} teeth of {} mm over {} mm, valleys at y = 0; Z2 = tan({angle} deg) = {tan:.5}",
                        tooth.length_mm / tooth.tooth_length_mm,
                        tooth.tooth_length_mm,
                        tooth.length_mm
                    ),
                ];
                (p, notes)
            })
        }
        _ => {
            let class = jrc_class(name)?;
            class.profile().map(|p| {
                let notes = class.notes(&p);
                (p, notes)
            })
        }
    };
    Some(result.map(|(p, mut notes)| {
        notes.push(REGEN_NOTE.to_string());
        (p, notes)
    }))
}

/// The file text that [`generate_builtin`] implies for a shipped profile.
pub fn generated_builtin_text(name: &str) -> Option<Result<String, ProfileError>> {
    generate_builtin(name).map(|r| r.map(|(p, notes)| to_csv(&p, &notes)))
}

/// The README's table for the shipped profiles (the embedded files).
pub fn builtin_roughness_table() -> Result<String, ProfileError> {
    let profiles: Vec<Profile> = builtin_names().iter().filter_map(|n| builtin(n)).collect();
    roughness_table(&profiles)
}

/// A markdown table: name, points, length, peak-to-valley height, Z2 at 0.5 mm, JRC by both correlations and,
/// for a JRC class, its JRC and accepted Z2 band.
pub fn roughness_table(profiles: &[Profile]) -> Result<String, ProfileError> {
    let mut s = String::from(
        "| profile | points | length (mm) | peak-to-valley (mm) | Z2 (0.5 mm) | JRC Tse & Cruden | JRC Jang et al. | class JRC | accepted Z2 band |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for p in profiles {
        let z = z2(p)?;
        let tc = jrc_tse_cruden(z);
        let tc = if tc.is_finite() {
            format!("{tc:.2}")
        } else {
            "undefined".to_string()
        };
        let (class_jrc, band) = match JRC_CLASSES.iter().find(|c| c.name == p.name) {
            Some(c) => {
                let (lo, hi) = c.z2_band();
                (format!("{}", c.jrc), format!("[{lo:.4}, {hi:.4}]"))
            }
            None => ("-".to_string(), "-".to_string()),
        };
        s.push_str(&format!(
            "| {} | {} | {:.1} | {:.3} | {z:.4} | {tc} | {:.2} | {class_jrc} | {band} |\n",
            p.name,
            p.points.len(),
            p.length_mm(),
            p.max_height_mm() - p.min_height_mm(),
            jrc_jang(z)
        ));
    }
    Ok(s)
}

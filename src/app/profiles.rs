//! `shearbox profiles`: Z2 and the JRC it implies by Tse & Cruden (1979) and Jang et al.
//! (2014), both at 0.5 mm sampling.

use anyhow::{Context, Result};
use shearbox::joints;

use super::cli::ProfilesArgs;

pub fn run(args: ProfilesArgs) -> Result<()> {
    let names: Vec<String> = if args.profiles.is_empty() {
        joints::builtin_names()
            .iter()
            .map(|s| s.to_string())
            .collect()
    } else {
        args.profiles
    };
    outln!(
        "{:<14} {:>6} {:>10} {:>8} {:>10} {:>10}",
        "profile",
        "points",
        "length_mm",
        "Z2",
        "JRC_tse",
        "JRC_jang"
    );
    for n in names {
        let p = match joints::builtin(&n) {
            Some(p) => p,
            None => joints::load_profile(std::path::Path::new(&n)).with_context(|| {
                format!("profile '{n}' is not embedded and could not be loaded")
            })?,
        };
        let r = joints::roughness_report(&p)?;
        let tse = r
            .jrc_tse_cruden
            .map_or("-".to_string(), |j| format!("{j:.2}"));
        outln!(
            "{:<14} {:>6} {:>10.2} {:>8.4} {:>10} {:>10.2}",
            r.name,
            r.points,
            r.length_mm,
            r.z2,
            tse,
            r.jrc_jang
        );
    }
    Ok(())
}

//! The profile file format (profiles/README.md): `#` comment lines, of which
//! `# name: ...`, `# source: ...` and `# sampling_mm: ...` are read as the header and any
//! other is a free note, then an optional `x_mm,y_mm` header row, then one `x,y` row per
//! point. A plain user CSV (with or without the header row, with or without comments) is
//! the same format with the header lines missing; fields may also be separated by
//! whitespace. The parser never panics: every failure is a [`ProfileError`].

use std::path::Path;

use super::error::ProfileError;
use super::profile::Profile;

const NUMBER: &str = "a decimal number such as 12.5 or -0.25e-1";

/// Reads a profile file; the error names the path.
pub fn load_profile(path: &Path) -> Result<Profile, ProfileError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ProfileError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| file.clone());
    parse_named(&bytes, &file, &stem)
}

/// Reads a profile file and checks that it covers a specimen of `length_mm`.
pub fn load_profile_for_specimen(path: &Path, length_mm: f64) -> Result<Profile, ProfileError> {
    let p = load_profile(path)?;
    p.validate_span_in(&path.display().to_string(), length_mm)?;
    Ok(p)
}

/// Parses raw bytes; `file` is used in messages and, without a `# name:` header, as the name.
pub fn parse_profile_bytes(bytes: &[u8], file: &str) -> Result<Profile, ProfileError> {
    parse_named(bytes, file, file)
}

/// Parses text; `file` is used in messages and, without a `# name:` header, as the name.
pub fn parse_profile(text: &str, file: &str) -> Result<Profile, ProfileError> {
    parse_text(text, file, file)
}

fn parse_named(bytes: &[u8], file: &str, default_name: &str) -> Result<Profile, ProfileError> {
    match std::str::from_utf8(bytes) {
        Ok(text) => parse_text(text, file, default_name),
        Err(e) => {
            let byte = e.valid_up_to();
            let line = 1 + bytes[..byte].iter().filter(|&&b| b == b'\n').count();
            Err(ProfileError::NotUtf8 {
                file: file.to_string(),
                line,
                byte,
            })
        }
    }
}

struct Header {
    name: Option<String>,
    source: Option<String>,
    sampling_mm: Option<f64>,
}

fn parse_text(text: &str, file: &str, default_name: &str) -> Result<Profile, ProfileError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut header = Header {
        name: None,
        source: None,
        sampling_mm: None,
    };
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut previous_line = 0usize;
    let mut seen_row = false;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() {
            continue;
        }
        if let Some(comment) = trimmed.strip_prefix('#') {
            read_header_line(comment, file, line, &mut header)?;
            continue;
        }
        let fields: Vec<&str> = if trimmed.contains(',') {
            trimmed.split(',').map(str::trim).collect()
        } else {
            trimmed.split_whitespace().collect()
        };
        if fields.len() != 2 {
            return Err(ProfileError::FieldCount {
                file: file.to_string(),
                line,
                found: fields.len(),
                text: trimmed.chars().take(80).collect(),
            });
        }
        // The first row may name the columns instead of holding a point.
        if !seen_row {
            seen_row = true;
            if is_column_header(fields[0], fields[1]) {
                continue;
            }
        }
        let x = parse_number(fields[0], "x_mm", file, line)?;
        let y = parse_number(fields[1], "y_mm", file, line)?;
        if let Some(&(previous, _)) = points.last()
            && x <= previous
        {
            return Err(ProfileError::NotIncreasing {
                file: file.to_string(),
                line,
                value: x,
                previous,
                previous_line,
            });
        }
        points.push((x, y));
        previous_line = line;
    }
    if points.len() < 2 {
        return Err(ProfileError::TooFewPoints {
            file: file.to_string(),
            count: points.len(),
        });
    }
    let n = points.len();
    let length = points[n - 1].0 - points[0].0;
    if !length.is_finite() {
        return Err(ProfileError::bad_parameter(
            file,
            "length_mm (x_last - x_first)",
            length,
            "a finite length",
        ));
    }
    let sampling_mm = header
        .sampling_mm
        .unwrap_or(length / (n - 1) as f64)
        .max(f64::MIN_POSITIVE);
    Ok(Profile {
        name: header.name.unwrap_or_else(|| default_name.to_string()),
        source: header.source.unwrap_or_else(|| format!("user file {file}")),
        sampling_mm,
        points,
    })
}

fn read_header_line(
    comment: &str,
    file: &str,
    line: usize,
    header: &mut Header,
) -> Result<(), ProfileError> {
    let Some((key, value)) = comment.split_once(':') else {
        return Ok(());
    };
    let key = key.trim();
    let value = value.trim();
    let bad = |allowed: &str| ProfileError::BadHeader {
        file: file.to_string(),
        line,
        field: key.to_string(),
        value: crate::labs::limits::tidy(value.to_string()),
        allowed: allowed.to_string(),
    };
    let slot_taken = match key {
        "name" => header.name.is_some(),
        "source" => header.source.is_some(),
        "sampling_mm" => header.sampling_mm.is_some(),
        _ => return Ok(()), // a free note that happens to contain a colon
    };
    if slot_taken {
        return Err(bad("each header field at most once"));
    }
    if value.is_empty() {
        return Err(bad("a non-empty value"));
    }
    match key {
        "name" => header.name = Some(value.to_string()),
        "source" => header.source = Some(value.to_string()),
        _ => match value.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => header.sampling_mm = Some(v),
            _ => return Err(bad("a finite number of millimetres > 0")),
        },
    }
    Ok(())
}

fn is_column_header(a: &str, b: &str) -> bool {
    let a = a.trim_matches('"').to_ascii_lowercase();
    let b = b.trim_matches('"').to_ascii_lowercase();
    matches!(
        (a.as_str(), b.as_str()),
        ("x_mm", "y_mm") | ("x", "y") | ("x (mm)", "y (mm)")
    )
}

fn parse_number(text: &str, field: &str, file: &str, line: usize) -> Result<f64, ProfileError> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= super::profile::COORDINATE_MAX_MM => Ok(v),
        Ok(_) => Err(ProfileError::OutOfRange {
            file: file.to_string(),
            line,
            field: field.to_string(),
            value: text.to_string(),
        }),
        Err(_) => Err(ProfileError::NotANumber {
            file: file.to_string(),
            line,
            field: field.to_string(),
            value: text.chars().take(40).collect(),
            allowed: NUMBER.to_string(),
        }),
    }
}

/// The file text of a profile: header, free notes (each becomes one `# ` line), the column
/// row, then the points with x to 4 and y to 6 decimals (0.1 µm and 1 nm: far below a
/// particle radius). [`parse_profile`] reads it back; generators round their heights to
/// the same decimals so that the round trip is exact.
pub fn to_csv(profile: &Profile, notes: &[String]) -> String {
    let mut s = String::new();
    s.push_str(&format!("# name: {}\n", one_line(&profile.name)));
    s.push_str(&format!("# source: {}\n", one_line(&profile.source)));
    s.push_str(&format!("# sampling_mm: {}\n", profile.sampling_mm));
    for note in notes {
        s.push_str(&format!("# {}\n", one_line(note)));
    }
    s.push_str("x_mm,y_mm\n");
    for &(x, y) in &profile.points {
        s.push_str(&format!("{:.4},{:.6}\n", x + 0.0, y + 0.0));
    }
    s
}

fn one_line(text: &str) -> String {
    text.replace(['\n', '\r'], " ")
}

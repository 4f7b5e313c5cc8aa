//! VTK output for ParaView (issue 17) through the real binary: `--vtk-every` writes every
//! kind's .vtp at the displacements asked and a .pvd series of each, and every file reads
//! back with counts that agree, finite numbers and the run's particle count; VTK's own
//! reader opens them where Python's `vtk` package is installed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

const BIN: &str = env!("CARGO_BIN_EXE_shearbox");
const KINDS: [&str; 6] = [
    "particles",
    "bonds",
    "contacts",
    "joints",
    "cracks",
    "walls",
];
const EVERY_MM: f64 = 0.1;
const MAX_SHEAR_MM: f64 = 0.2;

/// One small draft run, shared by the tests: a 40 × 16 mm saw-tooth joint by shear box
/// genesis (smooth joints at the interface), seconds of genesis and shear.
fn run() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("shearbox-vtk-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        let scene = d.join("scene.toml");
        std::fs::write(
            &scene,
            "name = \"vtk\"\nquality = \"draft\"\n[specimen]\nlength_mm = 40.0\nheight_mm = 16.0\n\
             [joint]\nprofile = \"sawtooth25\"\nmethod = \"genesis\"\n[test]\nnormal_stress_mpa = 2.0\n",
        )
        .unwrap();
        let out = d.join("out");
        let st = Command::new(BIN)
            .args(["run", scene.to_str().unwrap(), "--batch", "--quiet"])
            .args(["--set", &format!("test.max_shear_mm={MAX_SHEAR_MM}")])
            .args(["--vtk-every", &EVERY_MM.to_string()])
            .args(["--no-figures", "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(
            st.status.success(),
            "{}",
            String::from_utf8_lossy(&st.stderr)
        );
        out
    })
}

/// The counts of one .vtp, every array checked against them.
struct Counts {
    points: usize,
    cells: usize,
    step: f64,
}

fn numbers(node: roxmltree::Node, what: &str) -> Vec<f64> {
    let v: Vec<f64> = node
        .text()
        .unwrap_or("")
        .split_whitespace()
        .map(|w| w.parse().unwrap_or_else(|e| panic!("{what}: {w}: {e}")))
        .collect();
    assert!(
        v.iter().all(|x| x.is_finite()),
        "{what}: a non-finite value"
    );
    v
}

fn check_vtp(path: &Path) -> Counts {
    let what = path.display().to_string();
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{what}: {e}"));
    let root = doc.root_element();
    assert_eq!(root.attribute("type"), Some("PolyData"), "{what}");
    let piece = root
        .descendants()
        .find(|n| n.has_tag_name("Piece"))
        .unwrap();
    let count = |a: &str| -> usize { piece.attribute(a).unwrap().parse().unwrap() };
    let points = count("NumberOfPoints");
    let cells = count("NumberOfVerts") + count("NumberOfLines");
    let mut step = f64::NAN;
    for a in root.descendants().filter(|n| n.has_tag_name("DataArray")) {
        let name = a.attribute("Name").unwrap_or("Points");
        let comps: usize = a
            .attribute("NumberOfComponents")
            .map_or(1, |c| c.parse().unwrap());
        let v = numbers(a, &format!("{what} {name}"));
        let parent = a.parent_element().unwrap().tag_name().name();
        let tuples = match parent {
            "PointData" | "Points" => points,
            "CellData" => cells,
            "FieldData" => 1,
            "Verts" | "Lines" if name == "offsets" => cells,
            "Verts" | "Lines" => v.len(),
            other => panic!("{what}: DataArray {name} in {other}"),
        };
        assert_eq!(v.len(), comps * tuples, "{what} {parent} {name}");
        if let Some(n) = a.attribute("NumberOfTuples") {
            assert_eq!(n.parse::<usize>().unwrap(), tuples, "{what} {name}");
        }
        if parent == "Points" {
            assert!(
                v.iter().skip(2).step_by(3).all(|&z| z == 0.0),
                "{what}: z = 0"
            );
        }
        if name == "connectivity" {
            assert!(v.iter().all(|&k| (k as usize) < points), "{what}: {name}");
        }
        if parent == "FieldData" && name == "step" {
            step = v[0];
        }
    }
    Counts {
        points,
        cells,
        step,
    }
}

/// (timestep, file) of every DataSet of a .pvd.
fn series(pvd: &Path) -> Vec<(f64, String)> {
    let text = std::fs::read_to_string(pvd).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    assert_eq!(doc.root_element().attribute("type"), Some("Collection"));
    doc.descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .map(|n| {
            (
                n.attribute("timestep").unwrap().parse().unwrap(),
                n.attribute("file").unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn every_vtk_file_reads_back_with_counts_that_agree_and_the_series_lists_them_in_order() {
    let out = run();
    let vtk = out.join("vtk");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let particles = summary["particles"].as_u64().unwrap() as usize;
    let steps = summary["steps"].as_f64().unwrap();
    let mut listed = Vec::new();
    let mut joints = 0;
    for kind in KINDS {
        let frames = series(&vtk.join(format!("{kind}.pvd")));
        // A frame at the start of the shear and one at each multiple of the interval, each
        // written within a block of steps of its displacement.
        let expected = (MAX_SHEAR_MM / EVERY_MM).round() as usize + 1;
        assert_eq!(frames.len(), expected, "{kind}: {frames:?}");
        for (k, (t, file)) in frames.iter().enumerate() {
            let due = k as f64 * EVERY_MM;
            assert!(
                *t >= due - 1e-9 && *t < due + EVERY_MM,
                "{kind}: frame {k} at {t} mm"
            );
            assert!(file.starts_with(&format!("{kind}_")) && file.ends_with("mm.vtp"));
            let c = check_vtp(&vtk.join(file));
            assert!(
                c.step <= steps,
                "{file}: step {} after the run's {steps}",
                c.step
            );
            match kind {
                "particles" => {
                    assert_eq!(c.points, particles, "{file}: the summary's particles");
                    assert_eq!(c.cells, particles, "{file}: one vertex each");
                }
                "walls" => assert!(c.cells >= 6, "{file}: the rig's walls"),
                "bonds" | "contacts" => assert!(c.cells > 0, "{file}: a bonded specimen"),
                "joints" => joints += c.cells,
                _ => {}
            }
            listed.push(file.clone());
        }
        assert!(
            frames.windows(2).all(|w| w[0].0 < w[1].0),
            "{kind}: increasing timesteps {frames:?}"
        );
    }
    assert!(joints > 0, "a genesis joint has smooth-joint contacts");
    let mut on_disk: Vec<String> = std::fs::read_dir(&vtk)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".vtp"))
        .collect();
    on_disk.sort();
    listed.sort();
    assert_eq!(
        on_disk, listed,
        "every file listed, every listed file there"
    );
}

#[test]
fn vtks_own_reader_opens_every_file_with_the_same_counts() {
    // SHEARBOX_PYTHON names another interpreter (a virtual environment with `vtk`).
    let python = std::env::var("SHEARBOX_PYTHON").unwrap_or_else(|_| "python3".into());
    let has_vtk = Command::new(&python)
        .args(["-c", "import vtk"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_vtk {
        eprintln!("skipped: {python} vtk module not installed");
        return;
    }
    let vtk = run().join("vtk");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&vtk)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "vtp"))
        .collect();
    files.sort();
    let script = "import sys, vtk\n\
                  for f in sys.argv[1:]:\n\
                  \x20   r = vtk.vtkXMLPolyDataReader(); r.SetFileName(f); r.Update()\n\
                  \x20   if r.GetErrorCode(): sys.exit(f + ': read error ' + str(r.GetErrorCode()))\n\
                  \x20   d = r.GetOutput()\n\
                  \x20   print(d.GetNumberOfPoints(), d.GetNumberOfCells(), d.GetPointData().GetNumberOfArrays() + d.GetCellData().GetNumberOfArrays())\n";
    let o = Command::new(&python)
        .arg("-c")
        .arg(script)
        .args(&files)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    // VTK prints its reader's complaints on stderr without failing.
    assert!(!stderr.contains("ERROR"), "{stderr}");
    let read: Vec<String> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(str::to_string)
        .collect();
    assert_eq!(read.len(), files.len());
    let mut arrays = BTreeMap::new();
    for (f, line) in files.iter().zip(&read) {
        let mut w = line.split_whitespace().map(|x| x.parse::<usize>().unwrap());
        let c = check_vtp(f);
        assert_eq!(w.next(), Some(c.points), "{}", f.display());
        assert_eq!(w.next(), Some(c.cells), "{}", f.display());
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        arrays.insert(name, w.next().unwrap());
    }
    assert!(
        arrays.values().all(|&n| n > 0),
        "every array read: {arrays:?}"
    );
}

//! One VTK XML PolyData piece as ASCII text (VTK's "VTK File Formats", XML PolyData): points
//! in 3D with z = 0, one kind of cell (vertices or lines), and named arrays on the points,
//! the cells and the whole file. Every number is checked finite on the way out: a NaN read
//! by ParaView colours nothing and says nothing.

use std::fmt::Write;

use super::VtkError;

/// The numbers of one array, in the VTK type they are written as.
pub enum Values {
    F64(Vec<f64>),
    I32(Vec<i32>),
    I64(Vec<i64>),
}

impl Values {
    fn len(&self) -> usize {
        match self {
            Values::F64(v) => v.len(),
            Values::I32(v) => v.len(),
            Values::I64(v) => v.len(),
        }
    }

    fn vtk_type(&self) -> &'static str {
        match self {
            Values::F64(_) => "Float64",
            Values::I32(_) => "Int32",
            Values::I64(_) => "Int64",
        }
    }
}

/// A named array of `components` numbers per tuple.
pub struct Array {
    pub name: &'static str,
    pub components: usize,
    pub values: Values,
}

impl Array {
    pub fn scalars(name: &'static str, v: Vec<f64>) -> Array {
        Array {
            name,
            components: 1,
            values: Values::F64(v),
        }
    }

    pub fn ints(name: &'static str, v: Vec<i32>) -> Array {
        Array {
            name,
            components: 1,
            values: Values::I32(v),
        }
    }

    pub fn longs(name: &'static str, v: Vec<i64>) -> Array {
        Array {
            name,
            components: 1,
            values: Values::I64(v),
        }
    }

    /// Plane vectors as VTK's 3-component vectors (z = 0), so ParaView glyphs them.
    pub fn vectors(name: &'static str, v: &[[f64; 2]]) -> Array {
        Array {
            name,
            components: 3,
            values: Values::F64(v.iter().flat_map(|a| [a[0], a[1], 0.0]).collect()),
        }
    }

    /// Plane tensors [xx, xy, yx, yy] as VTK's row-major 3 × 3 (z row and column zero).
    pub fn tensors(name: &'static str, v: &[[f64; 4]]) -> Array {
        Array {
            name,
            components: 9,
            values: Values::F64(
                v.iter()
                    .flat_map(|t| [t[0], t[1], 0.0, t[2], t[3], 0.0, 0.0, 0.0, 0.0])
                    .collect(),
            ),
        }
    }

    fn tuples(&self) -> usize {
        self.values.len() / self.components.max(1)
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Cells {
    /// One vertex per point, in point order (particles, cracks).
    Verts,
    /// Polylines given by `PolyData::lines` (links, walls).
    Lines,
}

pub struct PolyData {
    pub points: Vec<[f64; 2]>,
    pub cells: Cells,
    /// Point indices of each polyline (`Cells::Lines` only).
    pub lines: Vec<Vec<usize>>,
    pub point_data: Vec<Array>,
    pub cell_data: Vec<Array>,
    /// One-tuple arrays about the whole file (step, time).
    pub field_data: Vec<Array>,
    /// A note kept in the file as an XML comment (what codes mean).
    pub note: Option<String>,
}

impl PolyData {
    pub fn new(cells: Cells) -> PolyData {
        PolyData {
            points: Vec::new(),
            cells,
            lines: Vec::new(),
            point_data: Vec::new(),
            cell_data: Vec::new(),
            field_data: Vec::new(),
            note: None,
        }
    }

    fn cell_count(&self) -> usize {
        match self.cells {
            Cells::Verts => self.points.len(),
            Cells::Lines => self.lines.len(),
        }
    }

    /// The file's text; refuses a non-finite number, naming its array and tuple.
    pub fn to_xml(&self) -> Result<String, VtkError> {
        let (n_points, n_cells) = (self.points.len(), self.cell_count());
        for (arrays, n) in [(&self.point_data, n_points), (&self.cell_data, n_cells)] {
            for a in arrays {
                // A programming error, not a state's: the writers below fill every array.
                assert_eq!(
                    a.tuples(),
                    n,
                    "{} has {} tuples for {n}",
                    a.name,
                    a.tuples()
                );
            }
        }
        let mut s = String::with_capacity(64 * (n_points + n_cells) + 1024);
        s.push_str("<?xml version=\"1.0\"?>\n");
        if let Some(note) = &self.note {
            // "--" may not appear inside an XML comment.
            let _ = writeln!(s, "<!-- {} -->", note.replace("--", "- -"));
        }
        s.push_str(
            "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n",
        );
        if !self.field_data.is_empty() {
            s.push_str("<FieldData>\n");
            for a in &self.field_data {
                array(&mut s, a, true)?;
            }
            s.push_str("</FieldData>\n");
        }
        let (verts, lines) = match self.cells {
            Cells::Verts => (n_cells, 0),
            Cells::Lines => (0, n_cells),
        };
        let _ = writeln!(
            s,
            "<Piece NumberOfPoints=\"{n_points}\" NumberOfVerts=\"{verts}\" NumberOfLines=\"{lines}\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">"
        );
        section(&mut s, "PointData", &self.point_data)?;
        section(&mut s, "CellData", &self.cell_data)?;
        s.push_str("<Points>\n");
        let coords = Array::vectors("Points", &self.points);
        array(&mut s, &coords, false)?;
        s.push_str("</Points>\n");
        let (tag, connectivity, offsets) = match self.cells {
            Cells::Verts => ("Verts", (0..n_points).collect(), (1..=n_points).collect()),
            Cells::Lines => {
                let mut offsets = Vec::with_capacity(self.lines.len());
                let mut at = 0;
                for l in &self.lines {
                    at += l.len();
                    offsets.push(at);
                }
                ("Lines", self.lines.concat(), offsets)
            }
        };
        let _ = writeln!(s, "<{tag}>");
        for (name, v) in [("connectivity", connectivity), ("offsets", offsets)] {
            let ints = Array::longs(name, v.into_iter().map(|k: usize| k as i64).collect());
            array(&mut s, &ints, true)?;
        }
        let _ = writeln!(s, "</{tag}>");
        s.push_str("</Piece>\n</PolyData>\n</VTKFile>\n");
        Ok(s)
    }
}

/// PointData or CellData, naming the first scalar, vector and tensor array as the ones
/// ParaView colours and glyphs by default.
fn section(s: &mut String, tag: &str, arrays: &[Array]) -> Result<(), VtkError> {
    let _ = write!(s, "<{tag}");
    for (attr, components) in [("Scalars", 1), ("Vectors", 3), ("Tensors", 9)] {
        if let Some(a) = arrays.iter().find(|a| a.components == components) {
            let _ = write!(s, " {attr}=\"{}\"", a.name);
        }
    }
    s.push_str(">\n");
    for a in arrays {
        array(s, a, true)?;
    }
    let _ = writeln!(s, "</{tag}>");
    Ok(())
}

/// One DataArray; `named` is false for the point coordinates, which VTK takes unnamed.
fn array(s: &mut String, a: &Array, named: bool) -> Result<(), VtkError> {
    let _ = write!(s, "<DataArray type=\"{}\"", a.values.vtk_type());
    if named {
        let _ = write!(s, " Name=\"{}\"", a.name);
    }
    if a.components != 1 {
        let _ = write!(s, " NumberOfComponents=\"{}\"", a.components);
    }
    let _ = write!(s, " NumberOfTuples=\"{}\" format=\"ascii\">", a.tuples());
    let per_line = a.components.max(1);
    match &a.values {
        Values::F64(v) => {
            for (k, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    return Err(VtkError::NonFinite {
                        array: a.name.to_string(),
                        tuple: k / per_line,
                        value: *x,
                    });
                }
                separate(s, k, per_line);
                // Shortest round-trip form; `{:e}` keeps 1e-300 short where `{}` would not.
                let _ = write!(s, "{x:e}");
            }
        }
        Values::I32(v) => {
            for (k, x) in v.iter().enumerate() {
                separate(s, k, per_line);
                let _ = write!(s, "{x}");
            }
        }
        Values::I64(v) => {
            for (k, x) in v.iter().enumerate() {
                separate(s, k, per_line);
                let _ = write!(s, "{x}");
            }
        }
    }
    s.push_str("</DataArray>\n");
    Ok(())
}

/// One tuple per line for vectors and tensors, a line of scalars every sixteen.
fn separate(s: &mut String, k: usize, per_line: usize) {
    let wrap = if per_line == 1 { 16 } else { per_line };
    s.push(if k.is_multiple_of(wrap) { '\n' } else { ' ' });
}

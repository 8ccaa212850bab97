//! Small molecules with the point groups chemistry textbooks give them, built from textbook
//! bond lengths (Å) and angles by a few construction rules (linear chains, AXₙ shapes about a
//! central atom, rings, staggered and eclipsed pairs, cages), so that each geometry has its
//! group *by construction*. [`noisy`] then moves them rigidly at random and perturbs every
//! coordinate, as measured coordinates would be.
//!
//! Used by the molecule tests (`tests/integration/molecules.rs`), and written out as one
//! multi-frame XYZ file by `cargo run --example molecules` for the side-by-side timing
//! against pymatgen (`scripts/pymatgen_compare.py`, docs/approx.md).
//!
//! The geometries are approximate (bond lengths to about 0.01 Å, angles to about a degree,
//! some ions and conformers idealised); what matters is that they are exactly symmetric
//! with the group named, and chemically plausible in scale.

use glam::{DMat3, DVec3};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::f64::consts::{PI, TAU};

/// One molecule: a name, its textbook point group (Schoenflies, `C∞v`/`D∞h` for linear
/// ones) and its atoms (element symbol, position in Å).
#[derive(Clone, Debug, PartialEq)]
pub struct Molecule {
    /// Common name or formula.
    pub name: String,
    /// Schoenflies symbol of its point group.
    pub group: &'static str,
    /// The atoms.
    pub atoms: Vec<(&'static str, DVec3)>,
}

impl Molecule {
    fn new(name: &str, group: &'static str, atoms: Vec<(&'static str, DVec3)>) -> Self {
        Self {
            name: name.to_string(),
            group,
            atoms,
        }
    }

    /// The molecule as one frame of standard XYZ (the comment line is its name and group).
    pub fn xyz(&self) -> String {
        let mut s = format!("{}\n{} {}\n", self.atoms.len(), self.name, self.group);
        for (el, p) in &self.atoms {
            s.push_str(&format!("{el} {:.6} {:.6} {:.6}\n", p.x, p.y, p.z));
        }
        s
    }
}

fn deg(a: f64) -> f64 {
    a.to_radians()
}

/// A unit vector at polar angle `theta` from +z and azimuth `phi` (radians).
fn dir(theta: f64, phi: f64) -> DVec3 {
    DVec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// Atoms on the z axis at the given heights.
fn linear(name: &str, group: &'static str, chain: &[(&'static str, f64)]) -> Molecule {
    let atoms = chain.iter().map(|&(e, z)| (e, DVec3::Z * z)).collect();
    Molecule::new(name, group, atoms)
}

/// A chain along z from bond lengths: `els[0]` at 0, each next one a bond further.
fn chain(name: &str, group: &'static str, els: &[&'static str], bonds: &[f64]) -> Molecule {
    let mut z = 0.0;
    let mut out = vec![(els[0], 0.0)];
    for (e, b) in els[1..].iter().zip(bonds) {
        z += b;
        out.push((*e, z));
    }
    linear(name, group, &out)
}

/// `A` at the origin and ligands `B` of bond length `r` in the given directions.
fn ax(a: &'static str, b: &'static str, r: f64, dirs: &[DVec3]) -> Vec<(&'static str, DVec3)> {
    let mut atoms = vec![(a, DVec3::ZERO)];
    atoms.extend(dirs.iter().map(|d| (b, *d * r)));
    atoms
}

/// Bent AB₂ (C2v): bond angle `angle` degrees.
fn bent(a: &'static str, b: &'static str, r: f64, angle: f64) -> Vec<(&'static str, DVec3)> {
    let h = deg(angle) / 2.0;
    ax(a, b, r, &[dir(h, 0.0), dir(-h, 0.0)])
}

/// Three directions at polar angle `theta` (radians) from +z, 120° apart, from azimuth `phi0`.
fn three(theta: f64, phi0: f64) -> [DVec3; 3] {
    [0.0, 1.0, 2.0].map(|k| dir(theta, phi0 + k * TAU / 3.0))
}

/// The polar angle (from −z) of three bonds whose mutual angle is `angle` degrees.
fn pyramid_theta(angle: f64) -> f64 {
    let s2 = (1.0 - deg(angle).cos()) / 1.5;
    PI - s2.sqrt().asin()
}

/// The tetrahedral directions.
fn tetra() -> [DVec3; 4] {
    [
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(1.0, -1.0, -1.0),
        DVec3::new(-1.0, 1.0, -1.0),
        DVec3::new(-1.0, -1.0, 1.0),
    ]
    .map(DVec3::normalize)
}

/// The octahedral directions.
fn octa() -> [DVec3; 6] {
    [
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ]
}

/// `n` directions in the xy plane from azimuth `phi0`.
fn ring_dirs(n: usize, phi0: f64) -> Vec<DVec3> {
    (0..n)
        .map(|k| dir(PI / 2.0, phi0 + TAU * k as f64 / n as f64))
        .collect()
}

/// A planar ring CₙXₙ (D_nh): ring atoms `a` with ring bond `d`, each with a substituent
/// `b` radially outward at bond `r`.
fn planar_ring(
    n: usize,
    a: &'static str,
    d: f64,
    b: &'static str,
    r: f64,
) -> Vec<(&'static str, DVec3)> {
    let radius = d / (2.0 * (PI / n as f64).sin());
    let mut atoms = Vec::new();
    for u in ring_dirs(n, 0.0) {
        atoms.push((a, u * radius));
        atoms.push((b, u * (radius + r)));
    }
    atoms
}

/// An `n`-ring with bond `d` and ring angle `angle` degrees, puckered with heights ±h
/// alternating (n even: chair / crown, D_(n/2)d): `(positions, sign of each height)`.
fn puckered_ring(n: usize, d: f64, angle: f64) -> Vec<(DVec3, f64)> {
    let alpha = TAU / n as f64;
    let r2 = d * d * (1.0 - deg(angle).cos()) / (2.0 * alpha.sin().powi(2));
    let h = ((d * d - 2.0 * r2 * (1.0 - alpha.cos())) / 4.0)
        .max(0.0)
        .sqrt();
    (0..n)
        .map(|k| {
            let s = if k % 2 == 0 { 1.0 } else { -1.0 };
            (
                dir(PI / 2.0, alpha * k as f64) * r2.sqrt() + DVec3::Z * s * h,
                s,
            )
        })
        .collect()
}

/// Two groups X–A(B₃) joined along z: A at ±`d`/2, three `B` on each at angle `abx`
/// (B–A–A, degrees) and bond `r`; `twist` is the azimuth of the lower set (60° staggered,
/// 0 eclipsed).
fn ethane_like(
    a: &'static str,
    b: [&'static str; 2],
    d: f64,
    r: [f64; 2],
    abx: f64,
    twist: f64,
) -> Vec<(&'static str, DVec3)> {
    let theta = PI - deg(abx);
    let mut atoms = vec![(a, DVec3::Z * d / 2.0), (a, -DVec3::Z * d / 2.0)];
    for u in three(theta, 0.0) {
        atoms.push((b[0], DVec3::Z * d / 2.0 + u * r[0]));
    }
    for u in three(theta, deg(twist)) {
        let v = DVec3::new(u.x, u.y, -u.z);
        atoms.push((b[1], -DVec3::Z * d / 2.0 + v * r[1]));
    }
    atoms
}

/// A planar X₂A=AX₂ (D2h, or C2v/C2h when the substituents differ): A at ±`d`/2 on x,
/// substituents at angle `xax` (X–A–X, degrees) and bond `r`; `subs` lists the four
/// substituents as (upper-right, lower-right, upper-left, lower-left).
fn ethylene_like(
    a: &'static str,
    d: f64,
    subs: [(&'static str, f64); 4],
    xax: f64,
) -> Vec<(&'static str, DVec3)> {
    let h = deg(xax) / 2.0;
    let (c, s) = (h.cos(), h.sin());
    let right = DVec3::X * d / 2.0;
    vec![
        (a, right),
        (a, -right),
        (subs[0].0, right + DVec3::new(c, s, 0.0) * subs[0].1),
        (subs[1].0, right + DVec3::new(c, -s, 0.0) * subs[1].1),
        (subs[2].0, -right + DVec3::new(-c, s, 0.0) * subs[2].1),
        (subs[3].0, -right + DVec3::new(-c, -s, 0.0) * subs[3].1),
    ]
}

/// X–A–A–X with A–A along z (bond `d`), A–X bond `r`, angle X–A–A `axa` degrees and
/// dihedral `dihedral` degrees (C2 for a general dihedral, C2h at 180°, C2v at 0°).
fn skew(
    a: &'static str,
    x: &'static str,
    d: f64,
    r: f64,
    axa: f64,
    dihedral: f64,
) -> Vec<(&'static str, DVec3)> {
    let theta = PI - deg(axa);
    let half = deg(dihedral) / 2.0;
    let top = DVec3::Z * d / 2.0;
    let u = dir(theta, half);
    let v = dir(theta, -half);
    vec![
        (a, top),
        (a, -top),
        (x, top + u * r),
        (x, -top + DVec3::new(v.x, v.y, -v.z) * r),
    ]
}

/// The regular dodecahedron's 20 vertices with edge `e` (Ih).
fn dodecahedron(e: f64) -> Vec<DVec3> {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v = Vec::new();
    for x in [-1.0, 1.0] {
        for y in [-1.0, 1.0] {
            for z in [-1.0, 1.0] {
                v.push(DVec3::new(x, y, z));
            }
            v.push(DVec3::new(0.0, x / phi, y * phi));
            v.push(DVec3::new(x / phi, y * phi, 0.0));
            v.push(DVec3::new(x * phi, 0.0, y / phi));
        }
    }
    let scale = e / (2.0 / phi);
    v.into_iter().map(|p| p * scale).collect()
}

/// The molecules, exactly symmetric (about 150, 2–20 atoms each).
pub fn textbook() -> Vec<Molecule> {
    let mut m = Vec::new();
    let mut add = |name: &str, group: &'static str, atoms: Vec<(&'static str, DVec3)>| {
        m.push(Molecule::new(name, group, atoms));
    };

    // Diatomics.
    for (el, d) in [
        ("H", 0.741),
        ("N", 1.098),
        ("O", 1.208),
        ("F", 1.412),
        ("Cl", 1.988),
        ("Br", 2.281),
        ("I", 2.666),
        ("Li", 2.673),
    ] {
        let mol = chain(&format!("{el}2"), "D∞h", &[el, el], &[d]);
        add(&mol.name, mol.group, mol.atoms);
    }
    for (a, b, d) in [
        ("C", "O", 1.128),
        ("N", "O", 1.151),
        ("H", "F", 0.917),
        ("H", "Cl", 1.275),
        ("H", "Br", 1.414),
        ("H", "I", 1.609),
        ("Li", "H", 1.595),
        ("Na", "Cl", 2.361),
        ("Cl", "F", 1.628),
        ("B", "F", 1.263),
    ] {
        let mol = chain(&format!("{a}{b}"), "C∞v", &[a, b], &[d]);
        add(&mol.name, mol.group, mol.atoms);
    }

    // Linear polyatomics.
    let lin: &[(&str, &'static str, &[&'static str], &[f64])] = &[
        ("CO2", "D∞h", &["O", "C", "O"], &[1.160, 1.160]),
        ("CS2", "D∞h", &["S", "C", "S"], &[1.553, 1.553]),
        ("BeCl2", "D∞h", &["Cl", "Be", "Cl"], &[1.791, 1.791]),
        ("BeF2", "D∞h", &["F", "Be", "F"], &[1.386, 1.386]),
        ("HgCl2", "D∞h", &["Cl", "Hg", "Cl"], &[2.252, 2.252]),
        ("XeF2", "D∞h", &["F", "Xe", "F"], &[1.977, 1.977]),
        ("KrF2", "D∞h", &["F", "Kr", "F"], &[1.889, 1.889]),
        ("N3-", "D∞h", &["N", "N", "N"], &[1.18, 1.18]),
        ("C2H2", "D∞h", &["H", "C", "C", "H"], &[1.063, 1.203, 1.063]),
        ("C2N2", "D∞h", &["N", "C", "C", "N"], &[1.154, 1.389, 1.154]),
        (
            "C4H2",
            "D∞h",
            &["H", "C", "C", "C", "C", "H"],
            &[1.06, 1.21, 1.37, 1.21, 1.06],
        ),
        (
            "C3O2",
            "D∞h",
            &["O", "C", "C", "C", "O"],
            &[1.163, 1.254, 1.254, 1.163],
        ),
        ("HCN", "C∞v", &["H", "C", "N"], &[1.066, 1.153]),
        ("FCN", "C∞v", &["F", "C", "N"], &[1.262, 1.159]),
        ("ClCN", "C∞v", &["Cl", "C", "N"], &[1.631, 1.160]),
        ("BrCN", "C∞v", &["Br", "C", "N"], &[1.789, 1.158]),
        ("OCS", "C∞v", &["O", "C", "S"], &[1.160, 1.560]),
        ("N2O", "C∞v", &["N", "N", "O"], &[1.128, 1.184]),
        ("HCCF", "C∞v", &["H", "C", "C", "F"], &[1.053, 1.198, 1.279]),
        (
            "HCCCl",
            "C∞v",
            &["H", "C", "C", "Cl"],
            &[1.055, 1.203, 1.637],
        ),
        (
            "HCCCN",
            "C∞v",
            &["H", "C", "C", "C", "N"],
            &[1.057, 1.203, 1.378, 1.159],
        ),
    ];
    for (name, g, els, bonds) in lin {
        let mol = chain(name, g, els, bonds);
        add(name, g, mol.atoms);
    }

    // Bent AB2 (C2v).
    for (name, a, b, r, angle) in [
        ("H2O", "O", "H", 0.958, 104.5),
        ("H2S", "S", "H", 1.336, 92.1),
        ("H2Se", "Se", "H", 1.460, 90.6),
        ("SO2", "S", "O", 1.432, 119.5),
        ("O3", "O", "O", 1.278, 116.8),
        ("NO2", "N", "O", 1.197, 134.3),
        ("OF2", "O", "F", 1.405, 103.1),
        ("Cl2O", "O", "Cl", 1.696, 110.9),
        ("SCl2", "S", "Cl", 2.014, 102.7),
        ("SF2", "S", "F", 1.589, 98.0),
        ("ClO2", "Cl", "O", 1.470, 117.6),
        ("NH2-", "N", "H", 1.03, 104.0),
    ] {
        add(name, "C2v", bent(a, b, r, angle));
    }

    // Trigonal planar AB3 (D3h).
    for (name, a, b, r) in [
        ("BF3", "B", "F", 1.307),
        ("BCl3", "B", "Cl", 1.742),
        ("BBr3", "B", "Br", 1.893),
        ("BH3", "B", "H", 1.19),
        ("SO3", "S", "O", 1.420),
        ("NO3-", "N", "O", 1.24),
        ("CO3 2-", "C", "O", 1.29),
        ("AlCl3", "Al", "Cl", 2.06),
    ] {
        add(name, "D3h", ax(a, b, r, &three(PI / 2.0, 0.0)));
    }

    // Trigonal pyramidal AB3 (C3v).
    for (name, a, b, r, angle) in [
        ("NH3", "N", "H", 1.012, 106.7),
        ("PH3", "P", "H", 1.420, 93.3),
        ("AsH3", "As", "H", 1.511, 92.1),
        ("SbH3", "Sb", "H", 1.707, 91.6),
        ("NF3", "N", "F", 1.365, 102.4),
        ("PF3", "P", "F", 1.570, 97.8),
        ("PCl3", "P", "Cl", 2.043, 100.3),
        ("AsCl3", "As", "Cl", 2.165, 98.6),
        ("H3O+", "O", "H", 0.976, 111.3),
        ("ClO3-", "Cl", "O", 1.49, 107.0),
    ] {
        add(name, "C3v", ax(a, b, r, &three(pyramid_theta(angle), 0.0)));
    }

    // Tetrahedral AB4 (Td).
    for (name, a, b, r) in [
        ("CH4", "C", "H", 1.087),
        ("CF4", "C", "F", 1.319),
        ("CCl4", "C", "Cl", 1.767),
        ("CBr4", "C", "Br", 1.935),
        ("SiH4", "Si", "H", 1.480),
        ("SiF4", "Si", "F", 1.554),
        ("SiCl4", "Si", "Cl", 2.019),
        ("GeH4", "Ge", "H", 1.525),
        ("GeCl4", "Ge", "Cl", 2.113),
        ("SnCl4", "Sn", "Cl", 2.280),
        ("TiCl4", "Ti", "Cl", 2.170),
        ("NH4+", "N", "H", 1.03),
        ("BF4-", "B", "F", 1.40),
        ("BH4-", "B", "H", 1.24),
        ("SO4 2-", "S", "O", 1.49),
        ("ClO4-", "Cl", "O", 1.44),
        ("PO4 3-", "P", "O", 1.54),
        ("XeO4", "Xe", "O", 1.736),
        ("OsO4", "Os", "O", 1.711),
    ] {
        add(name, "Td", ax(a, b, r, &tetra()));
    }

    // AB3C (C3v): C on the axis, three B at angle `cab` from it.
    for (name, a, b, c, rb, rc, cab) in [
        ("CH3F", "C", "H", "F", 1.095, 1.383, 108.7),
        ("CH3Cl", "C", "H", "Cl", 1.090, 1.785, 108.5),
        ("CH3Br", "C", "H", "Br", 1.086, 1.933, 107.7),
        ("CH3I", "C", "H", "I", 1.084, 2.136, 107.4),
        ("CHF3", "C", "F", "H", 1.332, 1.098, 110.1),
        ("CHCl3", "C", "Cl", "H", 1.758, 1.100, 107.6),
        ("SiH3Cl", "Si", "H", "Cl", 1.482, 2.048, 108.4),
        ("POCl3", "P", "Cl", "O", 1.993, 1.455, 114.7),
        ("PSCl3", "P", "Cl", "S", 2.011, 1.885, 116.2),
        ("POF3", "P", "F", "O", 1.524, 1.436, 113.9),
    ] {
        let mut atoms = ax(a, b, rb, &three(deg(cab), 0.0));
        atoms.push((c, DVec3::Z * rc));
        add(name, "C3v", atoms);
    }

    // AB2C2 (C2v): two B in the xz plane about +z, two C in the yz plane about −z.
    for (name, a, b, c, rb, rc, bab, cac) in [
        ("CH2F2", "C", "H", "F", 1.093, 1.357, 113.7, 108.3),
        ("CH2Cl2", "C", "H", "Cl", 1.087, 1.765, 111.5, 112.0),
        ("CH2Br2", "C", "H", "Br", 1.079, 1.925, 110.9, 112.9),
        ("SiH2Cl2", "Si", "H", "Cl", 1.480, 2.033, 111.3, 109.7),
        ("SO2Cl2", "S", "O", "Cl", 1.418, 2.012, 123.5, 100.3),
        ("SO2F2", "S", "O", "F", 1.397, 1.530, 123.0, 96.1),
    ] {
        let (hb, hc) = (deg(bab) / 2.0, deg(cac) / 2.0);
        let mut atoms = ax(a, b, rb, &[dir(hb, 0.0), dir(hb, PI)]);
        atoms.push((c, dir(PI - hc, PI / 2.0) * rc));
        atoms.push((c, dir(PI - hc, -PI / 2.0) * rc));
        add(name, "C2v", atoms);
    }

    // Planar AB2C with C on the axis (C2v): formaldehyde and relatives.
    for (name, a, b, c, rb, rc, bab) in [
        ("H2CO", "C", "H", "O", 1.111, 1.205, 116.1),
        ("H2CS", "C", "H", "S", 1.093, 1.611, 116.9),
        ("COCl2", "C", "Cl", "O", 1.742, 1.179, 111.8),
        ("COF2", "C", "F", "O", 1.317, 1.170, 107.6),
        ("F2CS", "C", "F", "S", 1.315, 1.589, 107.1),
    ] {
        let h = PI - deg(bab) / 2.0;
        let mut atoms = ax(a, b, rb, &[dir(h, 0.0), dir(-h, 0.0)]);
        atoms.push((c, DVec3::Z * rc));
        add(name, "C2v", atoms);
    }

    // T-shaped and seesaw (C2v).
    for (name, a, b, r_eq, r_ax, ang) in [
        ("ClF3", "Cl", "F", 1.598, 1.698, 87.5),
        ("BrF3", "Br", "F", 1.721, 1.810, 86.2),
    ] {
        let t = deg(ang);
        let atoms = vec![
            (a, DVec3::ZERO),
            (b, -DVec3::Z * r_eq),
            (b, dir(PI - t, 0.0) * r_ax),
            (b, dir(PI - t, PI) * r_ax),
        ];
        add(name, "C2v", atoms);
    }
    for (name, a, b, r_ax, r_eq, axax, eqeq) in [
        ("SF4", "S", "F", 1.646, 1.545, 173.1, 101.6),
        ("SeF4", "Se", "F", 1.771, 1.682, 169.2, 100.6),
        ("TeCl4", "Te", "Cl", 2.43, 2.29, 164.0, 103.0),
    ] {
        let (a2, e2) = (deg(axax) / 2.0, deg(eqeq) / 2.0);
        let atoms = vec![
            (a, DVec3::ZERO),
            (b, dir(PI - a2, 0.0) * r_ax),
            (b, dir(PI - a2, PI) * r_ax),
            (b, dir(PI - e2, PI / 2.0) * r_eq),
            (b, dir(PI - e2, -PI / 2.0) * r_eq),
        ];
        add(name, "C2v", atoms);
    }

    // Square planar AB4 (D4h).
    for (name, a, b, r) in [
        ("XeF4", "Xe", "F", 1.953),
        ("PtCl4 2-", "Pt", "Cl", 2.31),
        ("PdCl4 2-", "Pd", "Cl", 2.30),
        ("AuCl4-", "Au", "Cl", 2.28),
        ("ICl4-", "I", "Cl", 2.52),
        ("BrF4-", "Br", "F", 1.89),
    ] {
        add(name, "D4h", ax(a, b, r, &ring_dirs(4, 0.0)));
    }

    // Trigonal bipyramids AB5 (D3h).
    for (name, a, b, r_ax, r_eq) in [
        ("PF5", "P", "F", 1.577, 1.534),
        ("PCl5", "P", "Cl", 2.124, 2.020),
        ("AsF5", "As", "F", 1.711, 1.656),
        ("SbCl5", "Sb", "Cl", 2.338, 2.277),
    ] {
        let mut atoms = ax(a, b, r_eq, &three(PI / 2.0, 0.0));
        atoms.push((b, DVec3::Z * r_ax));
        atoms.push((b, -DVec3::Z * r_ax));
        add(name, "D3h", atoms);
    }

    // Square pyramids AB5 (C4v).
    for (name, a, b, r_ap, r_b, ang) in [
        ("BrF5", "Br", "F", 1.689, 1.774, 84.8),
        ("IF5", "I", "F", 1.844, 1.869, 81.9),
        ("ClF5", "Cl", "F", 1.571, 1.669, 86.0),
    ] {
        let mut atoms = ax(
            a,
            b,
            r_b,
            &[0.0, 1.0, 2.0, 3.0].map(|k| dir(deg(ang), k * PI / 2.0)),
        );
        atoms.push((b, DVec3::Z * r_ap));
        add(name, "C4v", atoms);
    }
    {
        // SF5Cl and XeOF4: one different apical ligand.
        let mut atoms = ax(
            "S",
            "F",
            1.588,
            &[0.0, 1.0, 2.0, 3.0].map(|k| dir(deg(90.5), k * PI / 2.0)),
        );
        atoms.push(("Cl", DVec3::Z * 2.047));
        atoms.push(("F", -DVec3::Z * 1.588));
        add("SF5Cl", "C4v", atoms);
        let mut atoms = ax(
            "Xe",
            "F",
            1.90,
            &[0.0, 1.0, 2.0, 3.0].map(|k| dir(deg(91.8), k * PI / 2.0)),
        );
        atoms.push(("O", DVec3::Z * 1.703));
        add("XeOF4", "C4v", atoms);
    }

    // Octahedral AB6 (Oh).
    for (name, a, b, r) in [
        ("SF6", "S", "F", 1.561),
        ("SeF6", "Se", "F", 1.688),
        ("TeF6", "Te", "F", 1.815),
        ("WF6", "W", "F", 1.832),
        ("MoF6", "Mo", "F", 1.820),
        ("UF6", "U", "F", 1.996),
        ("PF6-", "P", "F", 1.58),
        ("SiF6 2-", "Si", "F", 1.68),
        ("AlF6 3-", "Al", "F", 1.81),
    ] {
        add(name, "Oh", ax(a, b, r, &octa()));
    }
    // Pentagonal bipyramid IF7 (D5h).
    {
        let mut atoms = ax("I", "F", 1.858, &ring_dirs(5, 0.0));
        atoms.push(("F", DVec3::Z * 1.786));
        atoms.push(("F", -DVec3::Z * 1.786));
        add("IF7", "D5h", atoms);
    }

    // Carbonyls: A(CO)n with the O beyond each C.
    for (name, metal, dirs, group, rc) in [
        ("Ni(CO)4", "Ni", tetra().to_vec(), "Td", 1.838),
        ("Cr(CO)6", "Cr", octa().to_vec(), "Oh", 1.914),
        ("Mo(CO)6", "Mo", octa().to_vec(), "Oh", 2.063),
        ("W(CO)6", "W", octa().to_vec(), "Oh", 2.058),
        (
            "Fe(CO)5",
            "Fe",
            [three(PI / 2.0, 0.0).to_vec(), vec![DVec3::Z, -DVec3::Z]].concat(),
            "D3h",
            1.82,
        ),
    ] {
        let mut atoms = vec![(metal, DVec3::ZERO)];
        for d in &dirs {
            atoms.push(("C", *d * rc));
            atoms.push(("O", *d * (rc + 1.145)));
        }
        add(name, group, atoms);
    }

    // Ethylene family (planar, A=A along x).
    for (name, a, d, subs, xax, group) in [
        ("C2H4", "C", 1.339, [("H", 1.087); 4], 117.4, "D2h"),
        ("C2F4", "C", 1.311, [("F", 1.319); 4], 112.4, "D2h"),
        ("C2Cl4", "C", 1.354, [("Cl", 1.718); 4], 115.7, "D2h"),
        ("Si2H4", "Si", 2.14, [("H", 1.47); 4], 114.0, "D2h"),
        (
            "trans-C2H2Cl2",
            "C",
            1.332,
            [("H", 1.08), ("Cl", 1.73), ("Cl", 1.73), ("H", 1.08)],
            119.0,
            "C2h",
        ),
        (
            "cis-C2H2Cl2",
            "C",
            1.332,
            [("H", 1.08), ("Cl", 1.73), ("H", 1.08), ("Cl", 1.73)],
            119.0,
            "C2v",
        ),
        (
            "1,1-C2H2Cl2",
            "C",
            1.324,
            [("H", 1.08), ("H", 1.08), ("Cl", 1.71), ("Cl", 1.71)],
            116.0,
            "C2v",
        ),
        (
            "trans-C2H2F2",
            "C",
            1.329,
            [("H", 1.08), ("F", 1.337), ("F", 1.337), ("H", 1.08)],
            120.0,
            "C2h",
        ),
        (
            "cis-C2H2F2",
            "C",
            1.331,
            [("H", 1.08), ("F", 1.335), ("H", 1.08), ("F", 1.335)],
            120.0,
            "C2v",
        ),
        (
            "1,1-C2H2F2",
            "C",
            1.315,
            [("H", 1.078), ("H", 1.078), ("F", 1.323), ("F", 1.323)],
            109.3,
            "C2v",
        ),
    ] {
        add(name, group, ethylene_like(a, d, subs, xax));
    }
    // N2O4 (D2h) and Al2Cl6-like planar pieces.
    add(
        "N2O4",
        "D2h",
        ethylene_like("N", 1.78, [("O", 1.19); 4], 135.4),
    );
    {
        // Diborane and Al2Cl6 (D2h): two bridging atoms in the xy plane, four terminal
        // ones in the xz plane.
        for (name, a, bridge, term, half, yb, rt, tat) in [
            ("B2H6", "B", "H", "H", 0.885, 0.97, 1.19, 121.0),
            ("Al2Cl6", "Al", "Cl", "Cl", 1.605, 1.61, 2.06, 118.0),
        ] {
            let h = deg(tat) / 2.0;
            let mut atoms = vec![
                (a, DVec3::X * half),
                (a, -DVec3::X * half),
                (bridge, DVec3::Y * yb),
                (bridge, -DVec3::Y * yb),
            ];
            for sx in [1.0, -1.0] {
                for sz in [1.0, -1.0] {
                    let p = DVec3::new(sx * (half + rt * h.cos()), 0.0, sz * rt * h.sin());
                    atoms.push((term, p));
                }
            }
            add(name, "D2h", atoms);
        }
    }

    // X–A=A–X and X–A–A–X chains of four.
    for (name, a, x, d, r, axa, dih, group) in [
        ("trans-N2F2", "N", "F", 1.214, 1.396, 105.5, 180.0, "C2h"),
        ("cis-N2F2", "N", "F", 1.209, 1.409, 114.4, 0.0, "C2v"),
        ("trans-N2H2", "N", "H", 1.252, 1.028, 106.9, 180.0, "C2h"),
        ("cis-N2H2", "N", "H", 1.247, 1.040, 111.9, 0.0, "C2v"),
        ("H2O2", "O", "H", 1.475, 0.950, 94.8, 111.5, "C2"),
        ("H2S2", "S", "H", 2.055, 1.327, 91.3, 90.6, "C2"),
        ("S2Cl2", "S", "Cl", 1.931, 2.057, 108.2, 84.8, "C2"),
        ("S2F2", "S", "F", 1.890, 1.635, 108.3, 87.9, "C2"),
        ("O2F2", "O", "F", 1.217, 1.575, 109.5, 87.5, "C2"),
    ] {
        add(name, group, skew(a, x, d, r, axa, dih));
    }

    // Ethane family: staggered D3d, eclipsed D3h.
    for (name, a, b, d, r, abx, twist, group) in [
        (
            "C2H6 (staggered)",
            "C",
            "H",
            1.535,
            1.094,
            111.2,
            60.0,
            "D3d",
        ),
        ("C2H6 (eclipsed)", "C", "H", 1.535, 1.094, 111.2, 0.0, "D3h"),
        ("C2F6", "C", "F", 1.545, 1.326, 109.8, 60.0, "D3d"),
        ("C2Cl6", "C", "Cl", 1.564, 1.769, 110.0, 60.0, "D3d"),
        ("Si2H6", "Si", "H", 2.331, 1.492, 110.3, 60.0, "D3d"),
        ("Si2Cl6", "Si", "Cl", 2.32, 2.009, 109.7, 60.0, "D3d"),
    ] {
        add(name, group, ethane_like(a, [b, b], d, [r, r], abx, twist));
    }
    // Mixed ends, staggered: C3v.
    for (name, a, b, c, d, r, abx) in [
        ("CH3CF3", "C", "H", "F", 1.494, [1.085, 1.340], 110.0),
        ("CH3CCl3", "C", "H", "Cl", 1.541, [1.090, 1.771], 110.0),
    ] {
        add(name, "C3v", ethane_like(a, [b, c], d, r, abx, 60.0));
    }
    {
        // Ammonia borane H3N–BH3 (C3v, staggered) and acetonitrile CH3–C≡N (C3v).
        let mut atoms = vec![("N", DVec3::Z * 0.83), ("B", -DVec3::Z * 0.83)];
        for u in three(PI - deg(109.5), 0.0) {
            atoms.push(("H", DVec3::Z * 0.83 + u * 1.014));
        }
        for u in three(PI - deg(104.7), PI / 3.0) {
            atoms.push(("H", -DVec3::Z * 0.83 + DVec3::new(u.x, u.y, -u.z) * 1.216));
        }
        add("H3NBH3", "C3v", atoms);
        let mut atoms = vec![
            ("C", DVec3::ZERO),
            ("C", DVec3::Z * 1.458),
            ("N", DVec3::Z * (1.458 + 1.157)),
        ];
        for u in three(deg(109.7), 0.0) {
            atoms.push(("H", u * 1.087));
        }
        add("CH3CN", "C3v", atoms);
    }

    // Allene-like X2C=C=CX2 (D2d) and B2Cl4 (D2d, staggered planes).
    for (name, x, r, xcx) in [
        ("C3H4 (allene)", "H", 1.087, 118.2),
        ("C3F4", "F", 1.32, 110.0),
        ("C3Cl4", "Cl", 1.72, 114.0),
    ] {
        let h = deg(xcx) / 2.0;
        let e = 1.308;
        let mut atoms = vec![
            ("C", DVec3::ZERO),
            ("C", DVec3::Z * e),
            ("C", -DVec3::Z * e),
        ];
        for s in [1.0, -1.0] {
            atoms.push((x, DVec3::Z * e + dir(h, if s > 0.0 { 0.0 } else { PI }) * r));
            atoms.push((
                x,
                -DVec3::Z * e + dir(PI - h, if s > 0.0 { PI / 2.0 } else { -PI / 2.0 }) * r,
            ));
        }
        add(name, "D2d", atoms);
    }
    {
        let h = deg(120.0) / 2.0;
        let top = DVec3::Z * 0.875;
        let mut atoms = vec![("B", top), ("B", -top)];
        for phi in [0.0, PI] {
            atoms.push(("Cl", top + dir(h, phi) * 1.75));
        }
        for phi in [PI / 2.0, -PI / 2.0] {
            atoms.push(("Cl", -top + dir(PI - h, phi) * 1.75));
        }
        add("B2Cl4", "D2d", atoms);
    }

    // Planar rings (D_nh).
    for (name, n, a, d, b, r) in [
        ("C3H3+", 3, "C", 1.37, "H", 1.08),
        ("C4H4 2+", 4, "C", 1.43, "H", 1.08),
        ("C5H5-", 5, "C", 1.40, "H", 1.09),
        ("C6H6", 6, "C", 1.397, "H", 1.084),
        ("C6F6", 6, "C", 1.394, "F", 1.327),
        ("C6Cl6", 6, "C", 1.40, "Cl", 1.717),
        ("C7H7+", 7, "C", 1.40, "H", 1.09),
        ("C8H8 2-", 8, "C", 1.41, "H", 1.09),
    ] {
        let group = match n {
            3 => "D3h",
            4 => "D4h",
            5 => "D5h",
            6 => "D6h",
            7 => "D7h",
            _ => "D8h",
        };
        add(name, group, planar_ring(n, a, d, b, r));
    }
    // Substituted benzenes: one substituent C2v, para pairs D2h, 1,3,5 D3h.
    for (name, subs, group) in [
        ("C6H5F", [1, 0, 0, 0, 0, 0], "C2v"),
        ("C6H4F2 (para)", [1, 0, 0, 1, 0, 0], "D2h"),
        ("C6H4F2 (ortho)", [1, 1, 0, 0, 0, 0], "C2v"),
        ("C6H4F2 (meta)", [1, 0, 1, 0, 0, 0], "C2v"),
        ("C6H3F3 (1,3,5)", [1, 0, 1, 0, 1, 0], "D3h"),
        ("C6H5Cl", [2, 0, 0, 0, 0, 0], "C2v"),
        ("C6H4Cl2 (para)", [2, 0, 0, 2, 0, 0], "D2h"),
        ("C6H3Cl3 (1,3,5)", [2, 0, 2, 0, 2, 0], "D3h"),
    ] {
        let radius = 1.397;
        let mut atoms = Vec::new();
        for (k, u) in ring_dirs(6, 0.0).into_iter().enumerate() {
            atoms.push(("C", u * radius));
            let (el, r) = match subs[k] {
                0 => ("H", 1.084),
                1 => ("F", 1.354),
                _ => ("Cl", 1.737),
            };
            atoms.push((el, u * (radius + r)));
        }
        add(name, group, atoms);
    }
    {
        // Pyridine and pyrazine: ring N without H.
        for (name, ns, group) in [
            ("C5H5N (pyridine)", vec![0], "C2v"),
            ("C4H4N2 (pyrazine)", vec![0, 3], "D2h"),
            ("C4H4N2 (pyrimidine)", vec![0, 2], "C2v"),
            ("C3H3N3 (s-triazine)", vec![0, 2, 4], "D3h"),
        ] {
            let mut atoms = Vec::new();
            for (k, u) in ring_dirs(6, 0.0).into_iter().enumerate() {
                if ns.contains(&k) {
                    atoms.push(("N", u * 1.39));
                } else {
                    atoms.push(("C", u * 1.39));
                    atoms.push(("H", u * (1.39 + 1.08)));
                }
            }
            add(name, group, atoms);
        }
    }
    {
        // Naphthalene (D2h): two hexagons of side 1.40 sharing the edge on the y axis.
        let s = 1.40;
        let cx = s * 3f64.sqrt() / 2.0;
        let mut atoms = vec![("C", DVec3::Y * s / 2.0), ("C", -DVec3::Y * s / 2.0)];
        for side in [1.0, -1.0] {
            let centre = DVec3::X * cx * side;
            for k in [0.0, 1.0, 4.0, 5.0] {
                let a = deg(30.0 + 60.0 * k);
                let u = DVec3::new(side * a.cos(), a.sin(), 0.0);
                atoms.push(("C", centre + u * s));
                atoms.push(("H", centre + u * (s + 1.09)));
            }
        }
        add("C10H8 (naphthalene)", "D2h", atoms);
    }
    {
        // Cyclopropane (D3h): CH2 groups with H above and below the ring plane.
        let radius = 1.510 / 3f64.sqrt();
        let (h, r) = (deg(115.1) / 2.0, 1.083);
        let mut atoms = Vec::new();
        for u in ring_dirs(3, 0.0) {
            atoms.push(("C", u * radius));
            for s in [1.0, -1.0] {
                atoms.push(("H", u * (radius + r * h.cos()) + DVec3::Z * s * r * h.sin()));
            }
        }
        add("C3H6 (cyclopropane)", "D3h", atoms);
        // Boric acid B(OH)3 (C3h): each O–H turned the same way in the plane.
        let mut atoms = vec![("B", DVec3::ZERO)];
        for u in ring_dirs(3, 0.0) {
            let o = u * 1.361;
            let t = DVec3::Z.cross(u);
            atoms.push(("O", o));
            let a = deg(180.0 - 114.0);
            atoms.push(("H", o + (u * a.cos() + t * a.sin()) * 0.97));
        }
        add("B(OH)3", "C3h", atoms);
    }
    {
        // Chairs and crowns (D_(n/2)d): cyclohexane with axial and equatorial H, S8.
        let mut atoms = Vec::new();
        for (p, s) in puckered_ring(6, 1.536, 111.4) {
            atoms.push(("C", p));
            atoms.push(("H", p + DVec3::Z * s * 1.09));
            let out = (DVec3::new(p.x, p.y, 0.0).normalize() - DVec3::Z * s * 0.33).normalize();
            atoms.push(("H", p + out * 1.09));
        }
        add("C6H12 (chair)", "D3d", atoms);
        let atoms = puckered_ring(8, 2.05, 108.0)
            .into_iter()
            .map(|(p, _)| ("S", p))
            .collect();
        add("S8", "D4d", atoms);
        let atoms = puckered_ring(8, 2.35, 107.0)
            .into_iter()
            .map(|(p, _)| ("Se", p))
            .collect();
        add("Se8", "D4d", atoms);
    }
    {
        // Cages: P4, As4, tetrahedrane, cubane, prismane, C20.
        for (name, el, e) in [("P4", "P", 2.21), ("As4", "As", 2.44)] {
            let atoms = tetra()
                .iter()
                .map(|u| (el, *u * e / 8f64.sqrt() * 3f64.sqrt()))
                .collect();
            add(name, "Td", atoms);
        }
        let mut atoms = Vec::new();
        for u in tetra() {
            let c = u * 1.48 / 8f64.sqrt() * 3f64.sqrt();
            atoms.push(("C", c));
            atoms.push(("H", c + u * 1.07));
        }
        add("C4H4 (tetrahedrane)", "Td", atoms);
        let mut atoms = Vec::new();
        for x in [-1.0, 1.0] {
            for y in [-1.0, 1.0] {
                for z in [-1.0, 1.0] {
                    let u = DVec3::new(x, y, z);
                    atoms.push(("C", u * 1.571 / 2.0));
                    atoms.push(("H", u * 1.571 / 2.0 + u.normalize() * 1.10));
                }
            }
        }
        add("C8H8 (cubane)", "Oh", atoms);
        let mut atoms = Vec::new();
        let radius = 1.51 / 3f64.sqrt();
        for s in [1.0, -1.0] {
            for u in ring_dirs(3, 0.0) {
                let c = u * radius + DVec3::Z * s * 0.775;
                atoms.push(("C", c));
                atoms.push(("H", c + (u + DVec3::Z * s * 0.3).normalize() * 1.09));
            }
        }
        add("C6H6 (prismane)", "D3h", atoms);
        let atoms = dodecahedron(1.45).into_iter().map(|p| ("C", p)).collect();
        add("C20 (dodecahedrane cage)", "Ih", atoms);
    }

    // Planar Cs molecules (all atoms in one plane, no other symmetry).
    for (name, a, b, c, rb, rc, ang) in [
        ("HOCl", "O", "H", "Cl", 0.964, 1.690, 102.5),
        ("HOF", "O", "H", "F", 0.966, 1.442, 97.2),
        ("NOCl", "N", "O", "Cl", 1.139, 1.975, 113.3),
        ("NOF", "N", "O", "F", 1.136, 1.512, 110.1),
        ("HNO", "N", "H", "O", 1.090, 1.209, 108.6),
        ("HSCl", "S", "H", "Cl", 1.34, 2.05, 96.0),
    ] {
        let h = deg(ang) / 2.0;
        let atoms = vec![
            (a, DVec3::ZERO),
            (b, dir(h, 0.0) * rb),
            (c, dir(-h, 0.0) * rc),
        ];
        add(name, "Cs", atoms);
    }
    for (name, a, b, c, d, rb, rc, rd) in [
        ("CH2ClF", "C", "H", "Cl", "F", 1.08, 1.76, 1.36),
        ("CH2ClBr", "C", "H", "Cl", "Br", 1.08, 1.76, 1.93),
        ("SiH2ClF", "Si", "H", "Cl", "F", 1.47, 2.03, 1.59),
        ("CHCl2F", "C", "Cl", "H", "F", 1.76, 1.08, 1.36),
    ] {
        // Two equal ligands mirrored in the plane of the other two.
        let t = tetra();
        let atoms = vec![
            (a, DVec3::ZERO),
            (b, t[0] * rb),
            (b, t[3] * rb),
            (c, t[1] * rc),
            (d, t[2] * rd),
        ];
        add(name, "Cs", atoms);
    }
    {
        // Methanol (Cs, staggered).
        let mut atoms = vec![("C", DVec3::ZERO), ("O", DVec3::Z * 1.427)];
        for u in three(deg(109.0), 0.0) {
            atoms.push(("H", u * 1.094));
        }
        atoms.push(("H", DVec3::Z * 1.427 + dir(PI - deg(108.5), PI) * 0.956));
        add("CH3OH", "Cs", atoms);
    }

    // No symmetry (C1), and an inversion centre only (Ci).
    for (name, a, ligs) in [
        (
            "CHFClBr",
            "C",
            [("H", 1.09), ("F", 1.36), ("Cl", 1.76), ("Br", 1.93)],
        ),
        (
            "CHFClI",
            "C",
            [("H", 1.09), ("F", 1.36), ("Cl", 1.76), ("I", 2.14)],
        ),
        (
            "SiHFClBr",
            "Si",
            [("H", 1.47), ("F", 1.59), ("Cl", 2.03), ("Br", 2.19)],
        ),
    ] {
        let mut atoms = vec![(a, DVec3::ZERO)];
        for (u, (el, r)) in tetra().iter().zip(ligs) {
            atoms.push((el, *u * r));
        }
        add(name, "C1", atoms);
    }
    {
        let mut atoms = vec![("C", DVec3::Z * 0.77), ("C", -DVec3::Z * 0.77)];
        for (u, (el, r)) in
            three(PI - deg(110.0), 0.0)
                .iter()
                .zip([("H", 1.09), ("F", 1.36), ("Cl", 1.76)])
        {
            atoms.push((el, DVec3::Z * 0.77 + *u * r));
            atoms.push((el, -DVec3::Z * 0.77 - *u * r));
        }
        add("CHFCl-CHFCl (meso, anti)", "Ci", atoms);
    }
    m
}

/// A random rotation (uniform enough for tests: from a random unit quaternion).
fn random_rotation(rng: &mut SmallRng) -> DMat3 {
    loop {
        let q = [0; 4].map(|_| rng.random_range(-1.0..1.0));
        let n2: f64 = q.iter().map(|x| x * x).sum();
        if n2 > 1e-3 && n2 <= 1.0 {
            let n = n2.sqrt();
            let quat = glam::DQuat::from_xyzw(q[0] / n, q[1] / n, q[2] / n, q[3] / n);
            return DMat3::from_quat(quat);
        }
    }
}

/// The molecule moved by a random rotation and translation, then every coordinate moved by
/// a uniform random amount in `[-noise, noise]` Å. The same `seed` gives the same result.
pub fn noisy(m: &Molecule, noise: f64, seed: u64) -> Molecule {
    let mut rng = SmallRng::seed_from_u64(seed);
    let rot = random_rotation(&mut rng);
    let shift = DVec3::new(
        rng.random_range(-5.0..5.0),
        rng.random_range(-5.0..5.0),
        rng.random_range(-5.0..5.0),
    );
    let mut jitter = || {
        DVec3::new(
            rng.random_range(-noise..=noise),
            rng.random_range(-noise..=noise),
            rng.random_range(-noise..=noise),
        )
    };
    let atoms = m
        .atoms
        .iter()
        .map(|&(e, p)| (e, rot * p + shift + jitter()))
        .collect();
    Molecule {
        name: m.name.clone(),
        group: m.group,
        atoms,
    }
}

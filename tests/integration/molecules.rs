//! Small molecules (the root package's `molecules` generator: textbook geometries, each
//! exactly symmetric by construction) under a random rigid motion and ~0.01 Å noise: the
//! automatic tolerance rule gives every one its textbook point group, as the atoms' own
//! set (the first grouping), with atoms mapped only onto atoms of their element.

use symcore::{ApproxOptions, Format, PointCloud, ReadAs, ReadOptions, detect_approx, read_inputs};
use symmetry::molecules::{Molecule, noisy, textbook};

/// Noise per coordinate, Å (uniform in ±NOISE).
const NOISE: f64 = 0.01;

fn cloud(m: &Molecule) -> PointCloud {
    PointCloud::spatial(m.atoms.iter().map(|a| a.1).collect())
        .with_labels(m.atoms.iter().map(|a| a.0))
}

/// The point group of the molecule's own atoms (grouping 0: nothing merged).
fn group_of(c: &PointCloud) -> String {
    let r = detect_approx(c, &ApproxOptions::default()).unwrap();
    let g = &r.groupings[0];
    assert_eq!(g.tolerance[0], 0.0, "grouping 0 is the raw set");
    g.group.point_group_3d.clone()
}

#[test]
fn about_150_molecules_of_2_to_20_atoms() {
    let all = textbook();
    assert!(all.len() >= 150, "{} molecules", all.len());
    assert!(all.iter().all(|m| (2..=20).contains(&m.atoms.len())));
    // Every construction is exactly what it claims before the noise: its atoms are distinct.
    for m in &all {
        for (i, a) in m.atoms.iter().enumerate() {
            for b in &m.atoms[i + 1..] {
                assert!(
                    a.1.distance(b.1) > 0.5,
                    "{}: atoms {a:?} and {b:?} overlap",
                    m.name
                );
            }
        }
    }
}

#[test]
fn textbook_point_groups_under_noise() {
    let mut wrong = Vec::new();
    for (k, m) in textbook().iter().enumerate() {
        for seed in [1, 2] {
            let n = noisy(m, NOISE, 1000 * seed + k as u64);
            let got = group_of(&cloud(&n));
            if got != m.group {
                wrong.push(format!(
                    "{} (seed {seed}): {got}, textbook {}",
                    m.name, m.group
                ));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} wrong:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

/// The exactly symmetric geometries at a fixed small tolerance. (Under the automatic rule
/// an exact set shows no deviation to measure its noise by, so its tolerance is half its
/// unambiguity bound, at which a nearly planar O2F2 reads C2v: docs/approx.md.)
#[test]
fn exact_geometries_at_a_fixed_tolerance() {
    let mut wrong = Vec::new();
    for m in textbook() {
        let r = detect_approx(&cloud(&m), &ApproxOptions::default().eps(0.01)).unwrap();
        let got = r.groupings[0].group.point_group_3d.clone();
        if got != m.group {
            wrong.push(format!("{}: {got}, textbook {}", m.name, m.group));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn labels_decide_the_group() {
    // Unlabelled, CO is two points like H2 (D∞h); labelled, C∞v. Water without labels is
    // still C2v (the two H are the equal pair).
    let co = textbook().into_iter().find(|m| m.name == "CO").unwrap();
    let bare = PointCloud::spatial(co.atoms.iter().map(|a| a.1).collect());
    assert_eq!(group_of(&bare), "D∞h");
    assert_eq!(group_of(&cloud(&co)), "C∞v");
    // Pyridine: a benzene ring with one C–H replaced by N: C2v.
    let py = textbook()
        .into_iter()
        .find(|m| m.name.starts_with("C5H5N"))
        .unwrap();
    assert_eq!(group_of(&cloud(&noisy(&py, NOISE, 7))), "C2v");
}

#[test]
fn one_multi_frame_xyz_file_reads_as_one_input_per_molecule() {
    let all = textbook();
    let text: String = all.iter().map(|m| noisy(m, NOISE, 5).xyz()).collect();
    let inputs = read_inputs(&text, Format::Xyz, ReadAs::Points, &ReadOptions::default()).unwrap();
    assert_eq!(inputs.len(), all.len());
    for (input, m) in inputs.iter().zip(&all) {
        let c = input.points().unwrap();
        assert_eq!(c.points.len(), m.atoms.len());
        assert_eq!(c.label(0), Some(m.atoms[0].0));
    }
}

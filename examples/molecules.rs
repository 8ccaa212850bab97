//! Writes the test molecules (the root package's `molecules` generator, textbook geometries
//! under a random rigid motion and ±0.01 Å noise) as one multi-frame XYZ file, and their
//! textbook point groups as JSON lines, for side-by-side timing against other tools
//! (`scripts/pymatgen_compare.py`).
//!
//! `cargo run --release --example molecules -- OUT.xyz [GROUPS.jsonl]`

use symmetry::molecules::{noisy, textbook};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(out) = args.first() else {
        eprintln!("usage: molecules OUT.xyz [GROUPS.jsonl]");
        std::process::exit(2);
    };
    let all = textbook();
    let text: String = all
        .iter()
        .enumerate()
        .map(|(k, m)| noisy(m, 0.01, 5000 + k as u64).xyz())
        .collect();
    std::fs::write(out, text).unwrap_or_else(|e| panic!("{out}: {e}"));
    if let Some(groups) = args.get(1) {
        let lines: String = all
            .iter()
            .map(|m| format!("{{\"name\": {:?}, \"group\": {:?}}}\n", m.name, m.group))
            .collect();
        std::fs::write(groups, lines).unwrap_or_else(|e| panic!("{groups}: {e}"));
    }
    eprintln!("wrote {} molecules to {out}", all.len());
}

use glam::DVec2;
use symcore::symmetrize::frame::Frame;
use symcore::symmetrize::hypotheses::{build_problem, RingLayout};
use symcore::symmetrize::solve::{solve, SolveLimits};

#[test]
fn quick() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/");
    let text = std::fs::read_to_string(format!("{dir}anchors/miqp/reference.jsonl")).unwrap();
    for line in text.lines() {
        let r: serde_json::Value = serde_json::from_str(line).unwrap();
        let shape = r["shape"].as_str().unwrap();
        let solver = r["solver"].as_str().unwrap();
        if solver != "scip-bigm" || shape == "gear192" { continue; }
        let path = if shape == "gear192" { format!("{dir}anchors/miqp/gear192.obj") } else { format!("{dir}data/paper/{shape}.obj") };
        let s = symcore::formats::obj::read(&std::fs::read_to_string(path).unwrap()).unwrap();
        let pts: Vec<DVec2> = s.vertices().collect();
        let c = symcore::geometry::min_enclosing_circle(&pts).unwrap();
        let th = r["theta_deg"].as_f64().unwrap();
        let f = Frame { center: c.center, angle: th.to_radians(), scale: 1.0, f32_coords: true };
        let fp: Vec<DVec2> = pts.iter().map(|&p| f.to_frame(p)).collect();
        let pr = build_problem(&RingLayout::of(&s), &fp, 300.0, None);
        let t = std::time::Instant::now();
        let lim = SolveLimits { node_limit: 200_000, ..Default::default() };
        let sol = solve(&pr, &lim);
        let el = t.elapsed().as_secs_f64();
        let refobj = r["obj_polished"].as_f64().unwrap_or(f64::NAN);
        println!("{shape:20} {th:4} P={:4}/{:4} {} ours={:.9} ref={:.9} rel={:.2e} {:?} nodes={} t={:.4} ref_t={:.2}",
            pr.candidates.len(), r["n_pairs"], r["status"], sol.objective, refobj, (sol.objective-refobj)/refobj, sol.status, sol.nodes, el, r["wall_s"]);
    }
}

//! `GET /figures/...`: the figures' data agree with the solver endpoints at sampled points,
//! their edges are where the endpoints change their answer, every SVG is XML with its axes and
//! series, CSV has a header and a row per sample, and the bounds give 422.

use approx::assert_relative_eq;
use serde_json::{Value, json};

use crate::helpers::{Server, model, num};

/// `GET path` with an `Accept` header: (status, content type, body).
async fn get_as(s: &Server, path: &str, accept: &str) -> (u16, String, String) {
    let r = s
        .client
        .get(format!("{}{path}", s.base))
        .header("accept", accept)
        .send()
        .await
        .expect("request");
    let status = r.status().as_u16();
    let ct = r
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_owned();
    (status, ct, r.text().await.expect("body"))
}

/// The paper's nominal gait, as `POST /control` takes it.
fn paper_nominal() -> (Value, Value) {
    (json!({"human_speed_mps": 1.3}), json!({"gravity_mps2": 10}))
}

#[tokio::test]
async fn the_default_nominal_gait_is_the_papers_human_gait() {
    let s = Server::start().await;
    for name in ["feasible-region", "controllers", "basin", "capture"] {
        let a = s.get(&format!("/figures/{name}?resolution=2")).await;
        let g = &a.ok()["nominal"];
        // §5.1: 2θ₀ = 0.7508, w₀ = 0.3702, P₀ = 0.2072, T₀ = 1.78.
        assert_eq!(format!("{:.4}", num(g, "interleg_angle")), "0.7508");
        assert_eq!(format!("{:.4}", num(g, "midstance_speed")), "0.3702");
        assert_eq!(format!("{:.4}", num(g, "push_off")), "0.2072");
        assert_eq!(format!("{:.2}", num(g, "step_time")), "1.78");
    }
}

#[tokio::test]
async fn another_nominal_gait_is_the_one_post_gait_solves() {
    let s = Server::start().await;
    let a = s
        .get("/figures/controllers?step_length=0.6&speed=0.35&resolution=2")
        .await;
    let b = s
        .post("/gait", &json!({"step_length": 0.6, "speed": 0.35}))
        .await;
    assert_eq!(a.ok()["nominal"], *b.ok());
    let a = s
        .get("/figures/basin?human_speed_mps=1.1&gravity_mps2=9.81&leg_length_m=0.9&resolution=2")
        .await;
    let b = s
        .post(
            "/gait",
            &json!({"human_speed_mps": 1.1, "units": {"gravity_mps2": 9.81, "leg_length_m": 0.9}}),
        )
        .await;
    let mut want = b.ok().clone();
    want.as_object_mut().unwrap().remove("si");
    assert_eq!(a.ok()["nominal"], want);
}

#[tokio::test]
async fn the_feasible_region_lies_below_the_corrected_eqn_14() {
    let s = Server::start().await;
    let a = s.get("/figures/feasible-region?resolution=11").await;
    let f = a.ok();
    let boundary = f["boundary"].as_array().unwrap();
    assert_eq!(boundary.len(), 11);
    for p in boundary {
        let (w, th) = (num(p, "midstance_speed"), num(p, "half_angle"));
        assert_relative_eq!(
            th,
            ((w * w + 2.0) / 3.0).acos(),
            max_relative = 1e-12,
            epsilon = 1e-7
        );
        if !(0.05..0.95).contains(&w) {
            continue;
        }
        // Just below the boundary a steady gait exists; just above it leaves the ground.
        let inside = s
            .post(
                "/gait",
                &json!({"half_angle": th * 0.999, "midstance_speed": w}),
            )
            .await;
        inside.ok();
        let outside = s
            .post(
                "/gait",
                &json!({"half_angle": th * 1.001, "midstance_speed": w}),
            )
            .await;
        assert_eq!(
            outside.problem(422)["reason"],
            "takeoff_before_heel_strike",
            "w₀ = {w}"
        );
    }
}

#[tokio::test]
async fn a_basin_boundary_point_is_reachable_just_inside_and_not_just_outside() {
    let s = Server::start().await;
    let a = s.get("/figures/basin?resolution=9").await;
    let b = a.ok();
    let edges = b["edges"].as_array().unwrap();
    let names: Vec<&str> = edges.iter().map(|e| e["edge"].as_str().unwrap()).collect();
    assert_eq!(names, ["bottom", "right", "top", "left"]);
    let right = edges[1]["points"].as_array().unwrap();
    assert_eq!(right.len(), 9);
    let wc = num(b, "capture_speed");
    assert_eq!(num(&right[0], "from_speed"), wc);
    assert_eq!(num(&right[0], "to_speed"), 0.0);
    let reachable = |wi: f64, wt: f64| {
        let s = &s;
        async move {
            let a = s
                .post("/reachability", &json!({"from_speed": wi, "to_speed": wt}))
                .await;
            a.ok()["reachable"].as_bool().unwrap()
        }
    };
    for p in &right[1..right.len() - 1] {
        let (wi, wt) = (num(p, "from_speed"), num(p, "to_speed"));
        // The edge is the passive step on the take-off bound of Eqn 3 (independent model).
        let theta_f = ((wi * wi + 2.0) / 3.0).acos();
        let passive = model::next_speed(wi, theta_f, 0.0).unwrap();
        assert!((passive - wt).abs() < 1e-7, "({wi}, {wt}) vs {passive}");
        assert!(reachable(wi, wt + 1e-6).await, "({wi}, {wt}) + 1e-6");
        assert!(!reachable(wi, wt - 1e-6).await, "({wi}, {wt}) − 1e-6");
    }
    // The top edge: wᵢ₊₁ → 1.
    for wi in [0.1, 0.5, 0.9] {
        assert!(reachable(wi, 1.0 - 1e-6).await);
        assert!(!reachable(wi, 1.0 + 1e-6).await);
    }
    // The bottom corner: below the capture edge any slow-down works, above it not to 0⁺.
    assert!(reachable(wc - 1e-6, 1e-6).await);
    assert!(!reachable(wc + 1e-4, 1e-6).await);
}

#[tokio::test]
async fn the_basin_grid_agrees_with_post_reachability() {
    let s = Server::start().await;
    let a = s
        .get("/figures/basin?grid=true&resolution=8&min_from_speed=0.05&max_from_speed=0.99&min_to_speed=0.01&max_to_speed=0.99")
        .await;
    let g = &a.ok()["grid"];
    let (xs, ys) = (
        g["from_speeds"].as_array().unwrap(),
        g["to_speeds"].as_array().unwrap(),
    );
    let rows = g["reachable"].as_array().unwrap();
    assert_eq!((xs.len(), ys.len(), rows.len()), (8, 8, 8));
    let mut seen = [0, 0];
    for (j, wt) in ys.iter().enumerate() {
        for (i, wi) in xs.iter().enumerate() {
            let cell = rows[j][i].as_bool().unwrap();
            let r = s
                .post("/reachability", &json!({"from_speed": wi, "to_speed": wt}))
                .await;
            assert_eq!(r.ok()["reachable"], cell, "({wi}, {wt})");
            seen[usize::from(cell)] += 1;
        }
    }
    assert!(seen[0] > 0 && seen[1] > 0, "the grid crosses the edge");
}

#[tokio::test]
async fn the_capture_curve_ends_where_post_capture_starts_answering_422() {
    let s = Server::start().await;
    let a = s.get("/figures/capture?resolution=21").await;
    let c = a.ok();
    let edge = &c["edge"];
    let w = num(edge, "measured_speed");
    // Closed form (MODEL.md, written out here): at the edge the capture step's margin before
    // heel-strike is zero, v⁻² = cos θ, so w² = 3c − 2 with c = cos θ; with v⁻ cos 2θ =
    // 2 sin(θ/2) squared, 4c⁵ − 4c³ + 3c − 2 = 0.
    let c_edge = model::bisect(
        |c| 4.0 * c.powi(5) - 4.0 * c.powi(3) + 3.0 * c - 2.0,
        2.0 / 3.0,
        1.0,
    );
    let w_edge = (3.0 * c_edge - 2.0).sqrt();
    assert!((w - w_edge).abs() < 1e-9, "edge {w}, closed form {w_edge}");
    assert!(
        (num(edge, "half_angle") - c_edge.acos()).abs() < 1e-9,
        "{edge}"
    );
    let below = s.post("/capture", &json!({"speed": w - 1e-6})).await;
    let below = below.ok();
    assert!((num(below, "step_length") - num(edge, "step_length")).abs() < 1e-3);
    let above = s.post("/capture", &json!({"speed": w + 1e-6})).await;
    assert_eq!(above.problem(422)["reason"], "takeoff_before_heel_strike");
    for sample in c["samples"].as_array().unwrap() {
        let speed = num(sample, "measured_speed");
        let answer = s.post("/capture", &json!({"speed": speed})).await;
        if speed > 0.0 && speed < w {
            let k = answer.ok();
            assert_eq!(sample["half_angle"], k["half_angle"], "at {speed}");
            assert_eq!(sample["step_length"], k["step_length"], "at {speed}");
        } else {
            assert!(sample["step_length"].is_null(), "at {speed}");
            answer.problem(422);
        }
    }
}

/// `POST /control` for a batch of speeds with one strategy around the paper's gait.
async fn control_batch(s: &Server, speeds: &[f64], strategy: &str) -> Vec<Value> {
    let (nominal, units) = paper_nominal();
    let a = s
        .post(
            "/control",
            &json!({"nominal": nominal, "units": units, "measured_speeds": speeds, "strategy": strategy}),
        )
        .await;
    a.ok()["results"].as_array().unwrap().clone()
}

#[tokio::test]
async fn the_controller_curves_match_post_control() {
    let s = Server::start().await;
    let a = s.get("/figures/controllers?resolution=41").await;
    let c = a.ok();
    let samples = c["samples"].as_array().unwrap();
    // The endpoint rejects wᵢ = 0 as input; the figure has no answer there.
    let first = &samples[0];
    assert_eq!(num(first, "measured_speed"), 0.0);
    assert!(first["push_off"].is_null() && first["half_angle"].is_null());
    let samples = &samples[1..];
    let speeds: Vec<f64> = samples.iter().map(|x| num(x, "measured_speed")).collect();
    let push = control_batch(&s, &speeds, "push_off").await;
    let step = control_batch(&s, &speeds, "step_length").await;
    let switching = control_batch(&s, &speeds, "switching").await;
    let (mut push_answers, mut step_answers) = (0, 0);
    for (k, x) in samples.iter().enumerate() {
        assert_eq!(
            x["push_off"], push[k]["step"]["push_off"],
            "push-off at {k}"
        );
        assert_eq!(
            x["half_angle"], step[k]["step"]["half_angle"],
            "step at {k}"
        );
        assert_eq!(
            x["switching"], switching[k]["step"]["strategy_used"],
            "switching at {k}"
        );
        push_answers += usize::from(!x["push_off"].is_null());
        step_answers += usize::from(!x["half_angle"].is_null());
    }
    assert!(push_answers > 10 && step_answers > 10);
}

#[tokio::test]
async fn each_controller_edge_is_where_post_control_changes_its_answer() {
    let s = Server::start().await;
    let a = s.get("/figures/controllers?resolution=5").await;
    let c = a.ok();
    for (key, strategy) in [
        ("push_off_control", "push_off"),
        ("step_length_control", "step_length"),
        ("switching", "switching"),
    ] {
        let coverage = &c[key];
        let edges = coverage["edges"].as_array().unwrap();
        assert!(!edges.is_empty(), "{key} has edges");
        for e in edges {
            let w = num(e, "speed");
            let r = control_batch(&s, &[w - 1e-6, w + 1e-6], strategy).await;
            let answers = |x: &Value| x["step"].is_object();
            assert_ne!(answers(&r[0]), answers(&r[1]), "{key} at {w}");
            let problem = if answers(&r[0]) { &r[1] } else { &r[0] };
            assert_eq!(
                problem["problem"]["reason"], e["reason"],
                "{key} at {w}: {problem}"
            );
        }
        // The ranges tile the axis.
        let mut all: Vec<(f64, f64)> = ["answers", "no_answer"]
            .iter()
            .flat_map(|k| coverage[k].as_array().unwrap())
            .map(|i| (num(i, "min_speed"), num(i, "max_speed")))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(all.first().unwrap().0, 0.0);
        assert_eq!(all.last().unwrap().1, 1.0);
        assert!(all.windows(2).all(|p| p[0].1 == p[1].0), "{key}: {all:?}");
    }
    // §5.3.3: the switching controller has no one-step answer from about 0.77 (the paper reads
    // 0.78 off its Fig 3) to 1.
    let none = c["switching"]["no_answer"].as_array().unwrap();
    assert_eq!(none.len(), 1);
    assert!((num(&none[0], "min_speed") - 0.7699).abs() < 1e-4);
    // That edge independently: step-length control (P = P₀, landing on w₀) loses its answer
    // where the step's margin before heel-strike reaches zero, w² = 3 cos θ − 2 (Eqn 3); on
    // that curve, the θ whose step lands on w₀.
    let g = &c["nominal"];
    let (w0, p0) = (num(g, "midstance_speed"), num(g, "push_off"));
    let on_edge = |theta: f64| (3.0 * theta.cos() - 2.0).sqrt();
    // Past about θ = 0.57 such a step no longer reaches mid-stance: count it as short of w₀.
    let theta = model::bisect(
        |t| model::next_speed(on_edge(t), t, p0).map_or(-1.0, |w| w - w0),
        num(g, "half_angle"),
        0.8,
    );
    let takeoff_edge = on_edge(theta);
    assert!(
        (num(&none[0], "min_speed") - takeoff_edge).abs() < 1e-9,
        "{} vs {takeoff_edge}",
        none[0]
    );
    // Push-off control fails at P = 0: closed form (MODEL.md) at the nominal half-angle.
    let (w0, th0) = (num(g, "midstance_speed"), num(g, "half_angle"));
    let push_edge = model::bisect(|w| model::push_off_for(w, w0, th0), w0, 0.99);
    let first = &c["push_off_control"]["edges"][0];
    assert!((num(first, "speed") - push_edge).abs() < 1e-9);
    assert_eq!(first["reason"], "negative_push_off");
}

#[tokio::test]
async fn every_svg_parses_as_xml_with_its_axes_and_series() {
    let s = Server::start().await;
    let expected: [(&str, &[&str]); 4] = [
        (
            "feasible-region",
            &[
                "mid-stance speed w₀",
                "half inter-leg angle θ₀ (rad)",
                "boundary θ₀ = arccos((w₀² + 2)/3)",
                "feasible",
                "nominal gait",
            ],
        ),
        (
            "controllers",
            &[
                "measured mid-stance speed wᵢ",
                "push-off impulse P",
                "half inter-leg angle θ (rad)",
                "push-off control: P at θ = θ₀",
                "step-length control: θ at P = P₀",
                "switching controller answers",
                "no one-step answer",
            ],
        ),
        (
            "basin",
            &[
                "mid-stance speed now wᵢ",
                "mid-stance speed at the next step wᵢ₊₁",
                "reachable in one step",
                "steady walking wᵢ₊₁ = wᵢ",
                "right edge",
            ],
        ),
        (
            "capture",
            &[
                "measured mid-stance speed wᵢ",
                "capture step length D = 2 sin θ (leg lengths ℓ)",
                "no capture step",
                "edge: wᵢ = 0.7916",
            ],
        ),
    ];
    for (name, texts) in expected {
        for query in ["", "?resolution=31&min_speed=0.1&max_speed=0.9"] {
            let query = if name == "basin" && !query.is_empty() {
                "?resolution=31&min_from_speed=0.1&max_to_speed=0.9"
            } else {
                query
            };
            let (status, ct, body) =
                get_as(&s, &format!("/figures/{name}.svg{query}"), "*/*").await;
            assert_eq!(status, 200, "{name}: {body}");
            assert_eq!(ct, "image/svg+xml");
            let doc = roxmltree::Document::parse(&body)
                .unwrap_or_else(|e| panic!("{name}{query} is not XML: {e}"));
            let root = doc.root_element();
            assert_eq!(root.tag_name().name(), "svg");
            let all_text: Vec<String> = doc
                .descendants()
                .filter(|n| n.has_tag_name("text"))
                .map(|n| n.text().unwrap_or("").trim().to_owned())
                .collect();
            for t in texts {
                assert!(
                    all_text.iter().any(|x| x.contains(t)),
                    "{name}{query} lacks the text {t:?}: {all_text:?}"
                );
            }
            // The grey region (#C8C8C8) is drawn as a filled polygon.
            assert!(
                doc.descendants().any(|n| n.has_tag_name("polygon")
                    && n.attribute("fill") == Some("#C8C8C8")
                    || n.has_tag_name("polygon") && n.attribute("fill") == Some("#EBEBEB")),
                "{name}{query} has no shaded region"
            );
            // Nothing outside the document: no external references.
            assert!(!body.contains("href"), "{name} refers to something");
        }
    }
    // Fig 3's series in the paper's colours: blue dashed push-off, red solid step length.
    let (_, _, body) = get_as(&s, "/figures/controllers.svg", "*/*").await;
    assert!(body.contains("stroke=\"#1446C8\""));
    assert!(body.contains("stroke=\"#C81414\""));
    let (_, _, body) = get_as(&s, "/figures/basin.svg", "*/*").await;
    assert!(body.contains("stroke=\"#C81414\""), "the red diagonal");
}

#[tokio::test]
async fn csv_has_a_header_and_one_row_per_sample() {
    let s = Server::start().await;
    let cases = [
        (
            "/figures/feasible-region?resolution=17",
            "midstance_speed,half_angle",
            17,
        ),
        (
            "/figures/controllers?resolution=17",
            "measured_speed,push_off,half_angle,switching",
            17,
        ),
        (
            "/figures/capture?resolution=17",
            "measured_speed,half_angle,step_length",
            17,
        ),
        // Bottom and top and left have two points each, the right edge `resolution`.
        (
            "/figures/basin?resolution=17",
            "edge,from_speed,to_speed",
            23,
        ),
        (
            "/figures/basin?resolution=5&grid=true",
            "from_speed,to_speed,reachable",
            25,
        ),
    ];
    for (path, header, rows) in cases {
        let (status, ct, body) = get_as(&s, path, "text/csv").await;
        assert_eq!(status, 200, "{path}");
        assert_eq!(ct, "text/csv; charset=utf-8");
        let lines: Vec<&str> = body.lines().collect();
        assert_eq!(lines[0], header, "{path}");
        assert_eq!(lines.len() - 1, rows, "{path}");
        let columns = header.split(',').count();
        assert!(lines.iter().all(|l| l.split(',').count() == columns));
        assert!(!body.contains("NaN") && !body.contains("inf"), "{path}");
    }
    let (status, _, body) = get_as(&s, "/figures/basin", "image/png").await;
    assert_eq!(status, 406, "{body}");
}

#[tokio::test]
async fn figure_queries_beyond_their_bounds_are_422_with_a_pointer() {
    let s = Server::start().await;
    let cases = [
        ("/figures/controllers?resolution=1", "/resolution"),
        ("/figures/capture?resolution=10002", "/resolution"),
        ("/figures/basin?resolution=1001&grid=true", "/resolution"),
        ("/figures/basin.svg?resolution=20000", "/resolution"),
        ("/figures/feasible-region?resolution=lots", "/resolution"),
        ("/figures/feasible-region?resolution=-5", "/resolution"),
        ("/figures/controllers?min_speed=-0.1", "/min_speed"),
        ("/figures/capture.svg?max_speed=1.5", "/max_speed"),
        ("/figures/capture?min_speed=0.6&max_speed=0.4", "/min_speed"),
        ("/figures/basin?max_to_speed=NaN", "/max_to_speed"),
        ("/figures/basin?min_from_speed=inf", "/min_from_speed"),
        ("/figures/basin?grid=perhaps", "/grid"),
        ("/figures/controllers?colour=blue", "/colour"),
        (
            "/figures/controllers.svg?resolution=3&resolution=4",
            "/resolution",
        ),
        (
            "/figures/feasible-region?half_angle=2&midstance_speed=0.3",
            "/half_angle",
        ),
        ("/figures/feasible-region?gravity_mps2=0", "/gravity_mps2"),
    ];
    for (path, pointer) in cases {
        let a = s.get(path).await;
        let p = a.problem(422);
        assert_eq!(p["errors"][0]["pointer"], pointer, "{path}: {}", a.text);
    }
    // A nominal gait that does not exist: the reason, as from POST /gait.
    let a = s
        .get("/figures/controllers?half_angle=0.8&midstance_speed=0.9")
        .await;
    assert_eq!(a.problem(422)["reason"], "takeoff_before_heel_strike");
    // One quantity does not name a gait.
    s.get("/figures/basin?half_angle=0.3").await.problem(422);
}

#[tokio::test]
async fn a_large_basin_grid_is_answered_within_the_bounds() {
    let s = Server::start().await;
    let (status, _, body) =
        get_as(&s, "/figures/basin?grid=true&resolution=1000", "text/csv").await;
    assert_eq!(status, 200);
    assert_eq!(body.lines().count(), 1 + 1000 * 1000);
}

#[tokio::test]
async fn the_committed_figures_are_the_served_ones() {
    let s = Server::start().await;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures");
    if std::env::var_os("UPDATE_FIGURES").is_some() {
        compass_gait::write_figures(std::path::Path::new(dir)).unwrap();
    }
    for name in ["feasible-region", "controllers", "basin", "capture"] {
        let file = std::fs::read_to_string(format!("{dir}/{name}.svg"))
            .unwrap_or_else(|e| panic!("docs/figures/{name}.svg: {e}"));
        let (_, _, served) = get_as(&s, &format!("/figures/{name}.svg"), "*/*").await;
        assert!(
            file == served,
            "docs/figures/{name}.svg is stale: regenerate with `cargo run -- figures docs/figures` (or UPDATE_FIGURES=1 cargo test)"
        );
    }
}

#[tokio::test]
async fn the_home_page_is_self_contained_with_the_four_figures() {
    let s = Server::start().await;
    let (status, ct, page) = get_as(&s, "/", "text/html").await;
    assert_eq!(status, 200);
    assert_eq!(ct, "text/html; charset=utf-8");
    assert_eq!(page.matches("<svg ").count(), 4);
    assert!(!page.contains("<!-- figure:"), "a figure was not put in");
    for external in [
        "<script src",
        "<link",
        "@import",
        "url(",
        "src=\"http",
        "href=\"http",
    ] {
        assert!(!page.contains(external), "the page loads {external}");
    }
    for text in ["POST /gait", "curl -s", "<form id=\"gait-form\""] {
        assert!(page.contains(text), "the page lacks {text}");
    }
}

#[test]
fn the_spec_documents_the_figure_routes_and_their_parameters() {
    let spec = compass_gait::api::openapi::openapi_yaml();
    for name in ["feasible-region", "controllers", "basin", "capture"] {
        for path in [format!("/figures/{name}:"), format!("/figures/{name}.svg:")] {
            assert!(spec.contains(&format!("\n  {path}\n")), "spec lacks {path}");
        }
    }
    assert!(spec.contains("\n  /:\n"), "spec lacks the home page");
    for param in [
        "resolution",
        "min_speed",
        "max_speed",
        "min_from_speed",
        "max_to_speed",
        "grid",
        "human_speed_mps",
        "gravity_mps2",
        "step_length",
    ] {
        assert!(
            spec.contains(&format!("- name: {param}\n        in: query")),
            "spec lacks the query parameter {param}"
        );
    }
    assert!(spec.contains("image/svg+xml") && spec.contains("text/csv"));
}

#[tokio::test]
async fn odd_queries_are_never_a_server_error() {
    let s = Server::start().await;
    let long = "9".repeat(5000);
    let queries = [
        "resolution=".to_owned(),
        "min_speed=".to_owned(),
        "resolution=%ZZ".to_owned(),
        "%E2%82%AC=1".to_owned(),
        "=&&=".to_owned(),
        format!("resolution={long}"),
        format!("min_speed=0.{long}"),
        "min_speed=1e-320&max_speed=1e-310&resolution=3".to_owned(),
        "min_speed=0.9999999999999999&max_speed=1".to_owned(),
        "human_speed_mps=1e300".to_owned(),
        "human_speed_mps=5".to_owned(),
        "push_off=1e6&speed=1e6".to_owned(),
        "midstance_speed=0.999&half_angle=1e-9".to_owned(),
        "grid=true&resolution=2&min_from_speed=0.5&max_from_speed=0.5000000001".to_owned(),
    ];
    for name in [
        "feasible-region",
        "controllers",
        "basin",
        "capture",
        "feasible-region.svg",
        "controllers.svg",
        "basin.svg",
        "capture.svg",
    ] {
        for q in &queries {
            let (status, _, body) = get_as(&s, &format!("/figures/{name}?{q}"), "*/*").await;
            assert!(
                status == 200 || status == 422,
                "{name}?{}: {status} {body}",
                &q[..q.len().min(80)]
            );
            assert!(
                !body.contains("NaN") && !body.contains("inf\""),
                "{name}?{q}"
            );
        }
    }
}

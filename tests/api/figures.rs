//! `GET /figures/...`: the figures' data agree with the solver endpoints at sampled points,
//! their edges are where the endpoints change their answer, every SVG is XML with its axes and
//! series, CSV has a header and a row per sample, and the bounds give 422.

use approx::assert_relative_eq;
use compass_gait::gait::figures::{BasinEdge, Figure};
use compass_gait::gait::{Reason, Strategy};
use compass_gait::wire::{
    BasinQuery, BatchEntry, ControlRequest, CurveQuery, GaitOut, GaitRequest, ReachabilityRequest,
    UnitsIn,
};
use serde::Serialize;

use crate::helpers::{Server, by_angle_and_speed, capture, human, model, problem};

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

/// A figure's query: Figs 4, 3 and 6 take a [`CurveQuery`], Fig 5 a [`BasinQuery`].
#[derive(Debug, Serialize)]
#[serde(untagged)]
enum Query {
    Curve(CurveQuery),
    Basin(BasinQuery),
}

impl Query {
    /// The path of `figure` with this query, `suffix` (`""` or `".svg"`) after its name.
    fn path(&self, figure: Figure, suffix: &str) -> String {
        let query = serde_urlencoded::to_string(self).expect("a query string");
        let query = if query.is_empty() {
            query
        } else {
            format!("?{query}")
        };
        format!("/figures/{}{suffix}{query}", figure.name())
    }
}

/// `resolution` samples, for any figure.
fn at_resolution(figure: Figure, resolution: usize) -> Query {
    if figure == Figure::Basin {
        Query::Basin(BasinQuery {
            resolution: Some(resolution),
            ..BasinQuery::default()
        })
    } else {
        Query::Curve(CurveQuery {
            resolution: Some(resolution),
            ..CurveQuery::default()
        })
    }
}

/// The nominal gait a figure's data is drawn around, through the typed client.
async fn nominal_of(s: &Server, figure: Figure, query: &Query) -> GaitOut {
    match (figure, query) {
        (Figure::FeasibleRegion, Query::Curve(q)) => {
            s.api.feasible_region(q).await.unwrap().nominal
        }
        (Figure::Controllers, Query::Curve(q)) => s.api.controllers(q).await.unwrap().nominal,
        (Figure::Capture, Query::Curve(q)) => s.api.capture_figure(q).await.unwrap().nominal,
        (Figure::Basin, Query::Basin(q)) => s.api.basin(q).await.unwrap().nominal,
        _ => panic!("{figure:?} does not take {query:?}"),
    }
}

/// Whether one step takes `wi` to `wt`, as `POST /reachability` says.
async fn reachable(s: &Server, wi: f64, wt: f64) -> bool {
    let request = ReachabilityRequest {
        from_speed: wi,
        to_speed: wt,
        ..ReachabilityRequest::default()
    };
    s.api.reachability(&request).await.unwrap().reachable
}

#[tokio::test]
async fn the_default_nominal_gait_is_the_papers_human_gait() {
    let s = Server::start().await;
    for figure in Figure::ALL {
        let g = nominal_of(&s, figure, &at_resolution(figure, 2)).await;
        // §5.1: 2θ₀ = 0.7508, w₀ = 0.3702, P₀ = 0.2072, T₀ = 1.78.
        assert_eq!(format!("{:.4}", g.interleg_angle), "0.7508");
        assert_eq!(format!("{:.4}", g.midstance_speed), "0.3702");
        assert_eq!(format!("{:.4}", g.push_off), "0.2072");
        assert_eq!(format!("{:.2}", g.step_time), "1.78");
    }
}

#[tokio::test]
async fn another_nominal_gait_is_the_one_post_gait_solves() {
    let s = Server::start().await;
    let query = CurveQuery {
        step_length: Some(0.6),
        speed: Some(0.35),
        resolution: Some(2),
        ..CurveQuery::default()
    };
    let a = s.api.controllers(&query).await.unwrap();
    let request = GaitRequest {
        step_length: Some(0.6),
        speed: Some(0.35),
        ..GaitRequest::default()
    };
    let b = s.api.gait(&request).await.unwrap();
    assert_eq!(a.nominal, b);
    let query = BasinQuery {
        human_speed_mps: Some(1.1),
        gravity_mps2: Some(9.81),
        leg_length_m: Some(0.9),
        resolution: Some(2),
        ..BasinQuery::default()
    };
    let a = s.api.basin(&query).await.unwrap();
    let request = GaitRequest {
        human_speed_mps: Some(1.1),
        units: Some(UnitsIn {
            gravity_mps2: Some(9.81),
            leg_length_m: Some(0.9),
            ..UnitsIn::default()
        }),
        ..GaitRequest::default()
    };
    let b = s.api.gait(&request).await.unwrap();
    let want = GaitOut { si: None, ..b };
    assert_eq!(a.nominal, want);
}

#[tokio::test]
async fn the_feasible_region_lies_below_the_corrected_eqn_14() {
    let s = Server::start().await;
    let query = CurveQuery {
        resolution: Some(11),
        ..CurveQuery::default()
    };
    let f = s.api.feasible_region(&query).await.unwrap();
    let boundary = &f.boundary;
    assert_eq!(boundary.len(), 11);
    for p in boundary {
        let (w, th) = (p.midstance_speed, p.half_angle);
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
        let inside = s.api.gait(&by_angle_and_speed(th * 0.999, w)).await;
        inside.unwrap();
        let outside = s.api.gait(&by_angle_and_speed(th * 1.001, w)).await;
        assert_eq!(
            problem(outside, 422).reason,
            Some(Reason::TakeoffBeforeHeelStrike),
            "w₀ = {w}"
        );
    }
}

#[tokio::test]
async fn a_basin_boundary_point_is_reachable_just_inside_and_not_just_outside() {
    let s = Server::start().await;
    let query = BasinQuery {
        resolution: Some(9),
        ..BasinQuery::default()
    };
    let b = s.api.basin(&query).await.unwrap();
    let edges = &b.edges;
    let names: Vec<BasinEdge> = edges.iter().map(|e| e.edge).collect();
    assert_eq!(
        names,
        [
            BasinEdge::Bottom,
            BasinEdge::Right,
            BasinEdge::Top,
            BasinEdge::Left
        ]
    );
    let right = &edges[1].points;
    assert_eq!(right.len(), 9);
    let wc = b.capture_speed;
    assert_eq!(right[0].from_speed, wc);
    assert_eq!(right[0].to_speed, 0.0);
    for p in &right[1..right.len() - 1] {
        let (wi, wt) = (p.from_speed, p.to_speed);
        // The edge is the passive step on the take-off bound of Eqn 3 (independent model).
        let theta_f = ((wi * wi + 2.0) / 3.0).acos();
        let passive = model::next_speed(wi, theta_f, 0.0).unwrap();
        assert!((passive - wt).abs() < 1e-7, "({wi}, {wt}) vs {passive}");
        assert!(reachable(&s, wi, wt + 1e-6).await, "({wi}, {wt}) + 1e-6");
        assert!(!reachable(&s, wi, wt - 1e-6).await, "({wi}, {wt}) − 1e-6");
    }
    // The top edge: wᵢ₊₁ → 1.
    for wi in [0.1, 0.5, 0.9] {
        assert!(reachable(&s, wi, 1.0 - 1e-6).await);
        assert!(!reachable(&s, wi, 1.0 + 1e-6).await);
    }
    // The bottom corner: below the capture edge any slow-down works, above it not to 0⁺.
    assert!(reachable(&s, wc - 1e-6, 1e-6).await);
    assert!(!reachable(&s, wc + 1e-4, 1e-6).await);
}

#[tokio::test]
async fn the_basin_grid_agrees_with_post_reachability() {
    let s = Server::start().await;
    let query = BasinQuery {
        grid: Some(true),
        resolution: Some(8),
        min_from_speed: Some(0.05),
        max_from_speed: Some(0.99),
        min_to_speed: Some(0.01),
        max_to_speed: Some(0.99),
        ..BasinQuery::default()
    };
    let g = s.api.basin(&query).await.unwrap().grid.expect("grid");
    let (xs, ys) = (&g.from_speeds, &g.to_speeds);
    let rows = &g.reachable;
    assert_eq!((xs.len(), ys.len(), rows.len()), (8, 8, 8));
    let mut seen = [0, 0];
    for (j, &wt) in ys.iter().enumerate() {
        for (i, &wi) in xs.iter().enumerate() {
            let cell = rows[j][i];
            assert_eq!(reachable(&s, wi, wt).await, cell, "({wi}, {wt})");
            seen[usize::from(cell)] += 1;
        }
    }
    assert!(seen[0] > 0 && seen[1] > 0, "the grid crosses the edge");
}

#[tokio::test]
async fn the_capture_curve_ends_where_post_capture_starts_answering_422() {
    let s = Server::start().await;
    let query = CurveQuery {
        resolution: Some(21),
        ..CurveQuery::default()
    };
    let c = s.api.capture_figure(&query).await.unwrap();
    let edge = &c.edge;
    let w = edge.measured_speed;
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
    assert!((edge.half_angle - c_edge.acos()).abs() < 1e-9, "{edge:?}");
    let below = s.api.capture(&capture(w - 1e-6)).await.unwrap();
    assert!((below.step_length - edge.step_length).abs() < 1e-3);
    let above = s.api.capture(&capture(w + 1e-6)).await;
    assert_eq!(
        problem(above, 422).reason,
        Some(Reason::TakeoffBeforeHeelStrike)
    );
    for sample in &c.samples {
        let speed = sample.measured_speed;
        let answer = s.api.capture(&capture(speed)).await;
        if speed > 0.0 && speed < w {
            let k = answer.unwrap();
            assert_eq!(sample.half_angle, Some(k.half_angle), "at {speed}");
            assert_eq!(sample.step_length, Some(k.step_length), "at {speed}");
        } else {
            assert!(sample.step_length.is_none(), "at {speed}");
            problem(answer, 422);
        }
    }
}

/// `POST /control` for a batch of speeds with one strategy around the paper's gait.
async fn control_batch(s: &Server, speeds: &[f64], strategy: Strategy) -> Vec<BatchEntry> {
    let request = ControlRequest {
        nominal: human(),
        units: Some(UnitsIn {
            gravity_mps2: Some(10.0),
            ..UnitsIn::default()
        }),
        measured_speeds: Some(speeds.to_vec()),
        strategy,
        ..ControlRequest::default()
    };
    s.batch(&request).await.unwrap()
}

#[tokio::test]
async fn the_controller_curves_match_post_control() {
    let s = Server::start().await;
    let query = CurveQuery {
        resolution: Some(41),
        ..CurveQuery::default()
    };
    let c = s.api.controllers(&query).await.unwrap();
    let samples = &c.samples;
    // The endpoint rejects wᵢ = 0 as input; the figure has no answer there.
    let first = &samples[0];
    assert_eq!(first.measured_speed, 0.0);
    assert!(first.push_off.is_none() && first.half_angle.is_none());
    let samples = &samples[1..];
    let speeds: Vec<f64> = samples.iter().map(|x| x.measured_speed).collect();
    let push = control_batch(&s, &speeds, Strategy::PushOff).await;
    let step = control_batch(&s, &speeds, Strategy::StepLength).await;
    let switching = control_batch(&s, &speeds, Strategy::Switching).await;
    let (mut push_answers, mut step_answers) = (0, 0);
    for (k, x) in samples.iter().enumerate() {
        assert_eq!(
            x.push_off,
            push[k].step.as_ref().map(|st| st.push_off),
            "push-off at {k}"
        );
        assert_eq!(
            x.half_angle,
            step[k].step.as_ref().map(|st| st.half_angle),
            "step at {k}"
        );
        assert_eq!(
            x.switching,
            switching[k].step.as_ref().map(|st| st.strategy_used),
            "switching at {k}"
        );
        push_answers += usize::from(x.push_off.is_some());
        step_answers += usize::from(x.half_angle.is_some());
    }
    assert!(push_answers > 10 && step_answers > 10);
}

#[tokio::test]
async fn each_controller_edge_is_where_post_control_changes_its_answer() {
    let s = Server::start().await;
    let query = CurveQuery {
        resolution: Some(5),
        ..CurveQuery::default()
    };
    let c = s.api.controllers(&query).await.unwrap();
    for (key, coverage, strategy) in [
        ("push_off_control", &c.push_off_control, Strategy::PushOff),
        (
            "step_length_control",
            &c.step_length_control,
            Strategy::StepLength,
        ),
        ("switching", &c.switching, Strategy::Switching),
    ] {
        let edges = &coverage.edges;
        assert!(!edges.is_empty(), "{key} has edges");
        for e in edges {
            let w = e.speed;
            let r = control_batch(&s, &[w - 1e-6, w + 1e-6], strategy).await;
            let answers = |x: &BatchEntry| x.step.is_some();
            assert_ne!(answers(&r[0]), answers(&r[1]), "{key} at {w}");
            let problem = if answers(&r[0]) { &r[1] } else { &r[0] };
            assert_eq!(
                problem.problem.as_ref().expect("problem").reason,
                Some(e.reason),
                "{key} at {w}: {problem:?}"
            );
        }
        // The ranges tile the axis.
        let mut all: Vec<(f64, f64)> = coverage
            .answers
            .iter()
            .chain(&coverage.no_answer)
            .map(|i| (i.min_speed, i.max_speed))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(all.first().unwrap().0, 0.0);
        assert_eq!(all.last().unwrap().1, 1.0);
        assert!(all.windows(2).all(|p| p[0].1 == p[1].0), "{key}: {all:?}");
    }
    // §5.3.3: the switching controller has no one-step answer from about 0.77 (the paper reads
    // 0.78 off its Fig 3) to 1.
    let none = &c.switching.no_answer;
    assert_eq!(none.len(), 1);
    assert!((none[0].min_speed - 0.7699).abs() < 1e-4);
    // That edge independently: step-length control (P = P₀, landing on w₀) loses its answer
    // where the step's margin before heel-strike reaches zero, w² = 3 cos θ − 2 (Eqn 3); on
    // that curve, the θ whose step lands on w₀.
    let g = &c.nominal;
    let (w0, p0) = (g.midstance_speed, g.push_off);
    let on_edge = |theta: f64| (3.0 * theta.cos() - 2.0).sqrt();
    // Past about θ = 0.57 such a step no longer reaches mid-stance: count it as short of w₀.
    let theta = model::bisect(
        |t| model::next_speed(on_edge(t), t, p0).map_or(-1.0, |w| w - w0),
        g.half_angle,
        0.8,
    );
    let takeoff_edge = on_edge(theta);
    assert!(
        (none[0].min_speed - takeoff_edge).abs() < 1e-9,
        "{:?} vs {takeoff_edge}",
        none[0]
    );
    // Push-off control fails at P = 0: closed form (MODEL.md) at the nominal half-angle.
    let (w0, th0) = (g.midstance_speed, g.half_angle);
    let push_edge = model::bisect(|w| model::push_off_for(w, w0, th0), w0, 0.99);
    let first = &c.push_off_control.edges[0];
    assert!((first.speed - push_edge).abs() < 1e-9);
    assert_eq!(first.reason, Reason::NegativePushOff);
}

#[tokio::test]
async fn every_svg_parses_as_xml_with_its_axes_and_series() {
    let s = Server::start().await;
    let expected: [(Figure, &[&str]); 4] = [
        (
            Figure::FeasibleRegion,
            &[
                "mid-stance speed w₀",
                "half inter-leg angle θ₀ (rad)",
                "boundary θ₀ = arccos((w₀² + 2)/3)",
                "feasible",
                "nominal gait",
            ],
        ),
        (
            Figure::Controllers,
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
            Figure::Basin,
            &[
                "mid-stance speed now wᵢ",
                "mid-stance speed at the next step wᵢ₊₁",
                "reachable in one step",
                "steady walking wᵢ₊₁ = wᵢ",
                "right edge",
            ],
        ),
        (
            Figure::Capture,
            &[
                "measured mid-stance speed wᵢ",
                "capture step length D = 2 sin θ (leg lengths ℓ)",
                "no capture step",
                "edge: wᵢ = 0.7916",
            ],
        ),
    ];
    for (figure, texts) in expected {
        let narrower = if figure == Figure::Basin {
            Query::Basin(BasinQuery {
                resolution: Some(31),
                min_from_speed: Some(0.1),
                max_to_speed: Some(0.9),
                ..BasinQuery::default()
            })
        } else {
            Query::Curve(CurveQuery {
                resolution: Some(31),
                min_speed: Some(0.1),
                max_speed: Some(0.9),
                ..CurveQuery::default()
            })
        };
        let default = if figure == Figure::Basin {
            Query::Basin(BasinQuery::default())
        } else {
            Query::Curve(CurveQuery::default())
        };
        for query in [default, narrower] {
            let path = query.path(figure, ".svg");
            let body = s
                .api
                .figure_svg(figure, &query)
                .await
                .unwrap_or_else(|e| panic!("{path}: {e}"));
            // Served as SVG to any client, and the same drawing the typed client got.
            let (status, ct, served) = get_as(&s, &path, "*/*").await;
            assert_eq!(status, 200, "{path}: {served}");
            assert_eq!(ct, "image/svg+xml");
            assert!(
                served == body,
                "{path}: the client's SVG is not the served one"
            );
            let doc = roxmltree::Document::parse(&body)
                .unwrap_or_else(|e| panic!("{path} is not XML: {e}"));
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
                    "{path} lacks the text {t:?}: {all_text:?}"
                );
            }
            // The grey region (#C8C8C8) is drawn as a filled polygon.
            assert!(
                doc.descendants().any(|n| n.has_tag_name("polygon")
                    && n.attribute("fill") == Some("#C8C8C8")
                    || n.has_tag_name("polygon") && n.attribute("fill") == Some("#EBEBEB")),
                "{path} has no shaded region"
            );
            // Nothing outside the document: no external references.
            assert!(!body.contains("href"), "{path} refers to something");
        }
    }
    // Fig 3's series in the paper's colours: blue dashed push-off, red solid step length.
    let body = s
        .api
        .figure_svg(Figure::Controllers, &CurveQuery::default())
        .await
        .unwrap();
    assert!(body.contains("stroke=\"#1446C8\""));
    assert!(body.contains("stroke=\"#C81414\""));
    let body = s
        .api
        .figure_svg(Figure::Basin, &BasinQuery::default())
        .await
        .unwrap();
    assert!(body.contains("stroke=\"#C81414\""), "the red diagonal");
}

#[tokio::test]
async fn csv_has_a_header_and_one_row_per_sample() {
    let s = Server::start().await;
    let cases = [
        (
            Figure::FeasibleRegion,
            at_resolution(Figure::FeasibleRegion, 17),
            "midstance_speed,half_angle",
            17,
        ),
        (
            Figure::Controllers,
            at_resolution(Figure::Controllers, 17),
            "measured_speed,push_off,half_angle,switching",
            17,
        ),
        (
            Figure::Capture,
            at_resolution(Figure::Capture, 17),
            "measured_speed,half_angle,step_length",
            17,
        ),
        // Bottom and top and left have two points each, the right edge `resolution`.
        (
            Figure::Basin,
            at_resolution(Figure::Basin, 17),
            "edge,from_speed,to_speed",
            23,
        ),
        (
            Figure::Basin,
            Query::Basin(BasinQuery {
                resolution: Some(5),
                grid: Some(true),
                ..BasinQuery::default()
            }),
            "from_speed,to_speed,reachable",
            25,
        ),
    ];
    for (figure, query, header, rows) in cases {
        let path = query.path(figure, "");
        let body = s
            .api
            .figure_csv(figure, &query)
            .await
            .unwrap_or_else(|e| panic!("{path}: {e}"));
        // Served as CSV in UTF-8, and the same table the typed client got.
        let (status, ct, served) = get_as(&s, &path, "text/csv").await;
        assert_eq!(status, 200, "{path}");
        assert_eq!(ct, "text/csv; charset=utf-8");
        assert!(
            served == body,
            "{path}: the client's CSV is not the served one"
        );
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
    let query = CurveQuery {
        half_angle: Some(0.8),
        midstance_speed: Some(0.9),
        ..CurveQuery::default()
    };
    let a = s.api.controllers(&query).await;
    assert_eq!(
        problem(a, 422).reason,
        Some(Reason::TakeoffBeforeHeelStrike)
    );
    // One quantity does not name a gait.
    let query = BasinQuery {
        half_angle: Some(0.3),
        ..BasinQuery::default()
    };
    problem(s.api.basin(&query).await, 422);
}

#[tokio::test]
async fn a_large_basin_grid_is_answered_within_the_bounds() {
    let s = Server::start().await;
    let query = BasinQuery {
        grid: Some(true),
        resolution: Some(1000),
        ..BasinQuery::default()
    };
    let body = s.api.figure_csv(Figure::Basin, &query).await.unwrap();
    assert_eq!(body.lines().count(), 1 + 1000 * 1000);
}

#[tokio::test]
async fn the_committed_figures_are_the_served_ones() {
    let s = Server::start().await;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures");
    if std::env::var_os("UPDATE_FIGURES").is_some() {
        compass_gait::write_figures(std::path::Path::new(dir)).unwrap();
    }
    let curb = format!("controllers.svg?step_height={}", compass_gait::CURB_HEIGHT);
    for (name, path) in [
        ("feasible-region", "feasible-region.svg"),
        ("controllers", "controllers.svg"),
        ("basin", "basin.svg"),
        ("capture", "capture.svg"),
        ("controllers-step-up", curb.as_str()),
    ] {
        let file = std::fs::read_to_string(format!("{dir}/{name}.svg"))
            .unwrap_or_else(|e| panic!("docs/figures/{name}.svg: {e}"));
        let (_, _, served) = get_as(&s, &format!("/figures/{path}"), "*/*").await;
        assert!(
            file == served,
            "docs/figures/{name}.svg is stale: regenerate with `cargo run -- figures docs/figures` (or UPDATE_FIGURES=1 cargo test)"
        );
    }
    // The curb plan, as POST /control/plan draws it.
    let g = compass_gait::gait::figures::paper_nominal().unwrap();
    let body = serde_json::json!({
        "nominal": {"half_angle": g.half_angle, "midstance_speed": g.midstance_speed},
        "measured_speed": g.midstance_speed,
        "horizon": 15,
        "terrain": [0, 0, 0, 0, 0, 0, 0, compass_gait::CURB_HEIGHT],
        "arrival_time": 15.0 * g.step_time,
        "limits": {"min_half_angle": g.half_angle, "max_half_angle": g.half_angle},
        "compare": "reactive",
    });
    let served = s
        .client
        .post(format!("{}/control/plan", s.base))
        .header("accept", "image/svg+xml")
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(served.status(), 200);
    assert_eq!(served.headers()["content-type"], "image/svg+xml");
    let served = served.text().await.unwrap();
    let file = std::fs::read_to_string(format!("{dir}/plan-curb.svg")).unwrap();
    assert!(
        file == served,
        "docs/figures/plan-curb.svg is stale: regenerate with `cargo run -- figures docs/figures`"
    );
    // Only an N-step plan is drawn.
    let fewest = s
        .client
        .post(format!("{}/control/plan", s.base))
        .header("accept", "image/svg+xml")
        .json(&serde_json::json!({"nominal": {"human_speed_mps": 1.3}, "measured_speed": 0.9}))
        .send()
        .await
        .unwrap();
    assert_eq!(fewest.status(), 406);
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

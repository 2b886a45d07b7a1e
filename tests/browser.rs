//! The home page in a real browser: headless Chromium loads `GET /` from the running server
//! with a query that fills a form and submits it (`form.requestSubmit()`, so the page's own
//! submit handler calls the API: `POST /gait` for the first form; `POST /gait`, then
//! `POST /control/plan` as JSON and as SVG for the second), and the answer must appear in the
//! DOM.
//!
//! A test target of its own, so that `cargo test` passes on a machine without a browser:
//! there each test says loudly (on standard error, past the test harness's capture) that it
//! skipped. Where the browser is required (`CI` set, or `COMPASS_GAIT_REQUIRE_BROWSER=1`, which
//! `scripts/test.sh` sets after installing Debian's `chromium`), a missing browser fails.
//! `CHROMIUM` names another binary than `/usr/bin/chromium`.

use std::io::Write as _;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use compass_gait::client::Client;
use compass_gait::config::Config;
use compass_gait::wire::{
    Compare, GaitIn, GaitRequest, HorizonOut, LimitsIn, PlanRequest, UnitsIn,
};
use tokio::net::TcpListener;

/// The longest a page load may take, wall clock, before the browser is killed.
const BROWSER_TIMEOUT: Duration = Duration::from_secs(90);

/// The browser, or `None` when there is none and none is required (after saying so).
fn chromium(test: &str) -> Option<String> {
    let path = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".to_owned());
    if std::path::Path::new(&path).exists() {
        return Some(path);
    }
    let required = std::env::var_os("CI").is_some_and(|v| !v.is_empty())
        || std::env::var("COMPASS_GAIT_REQUIRE_BROWSER").is_ok_and(|v| v == "1");
    assert!(
        !required,
        "no browser at {path}, and CI or COMPASS_GAIT_REQUIRE_BROWSER=1 requires one: run scripts/test.sh (it installs Debian's chromium) or set CHROMIUM"
    );
    // Straight to the standard error, which the test harness does not capture.
    let _ = writeln!(
        std::io::stderr(),
        "\n*** SKIPPED {test}: no browser at {path} (install Debian's chromium, or run scripts/test.sh) ***\n"
    );
    None
}

/// The service on 127.0.0.1:<ephemeral>, and its base URL.
async fn server() -> String {
    let listener = TcpListener::bind("127.0.0.1:0").await.expect("bind");
    let base = format!("http://{}", listener.local_addr().expect("addr"));
    let config = Config::from_args::<&str>(&[]).expect("default config");
    tokio::spawn(compass_gait::run(listener, config, std::future::pending()));
    base
}

/// The DOM of `url` after its scripts ran (and the fetches they started finished), from
/// headless Chromium with a fresh profile; bounded by [`BROWSER_TIMEOUT`].
fn dump_dom(browser: &str, url: &str) -> String {
    static RUNS: AtomicUsize = AtomicUsize::new(0);
    let profile = std::env::temp_dir().join(format!(
        "compass-gait-chromium-{}-{}",
        std::process::id(),
        RUNS.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = std::fs::remove_dir_all(&profile);
    std::fs::create_dir_all(&profile).expect("profile dir");
    let out_path = profile.join("dom.html");
    let out = std::fs::File::create(&out_path).expect("dom file");
    let err_path = profile.join("stderr.txt");
    let err = std::fs::File::create(&err_path).expect("stderr file");
    let mut child = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-dev-shm-usage",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--virtual-time-budget=10000")
        .arg("--dump-dom")
        .arg(url)
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .spawn()
        .expect("start chromium");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for chromium") {
            break status;
        }
        if start.elapsed() > BROWSER_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            let _ = std::fs::remove_dir_all(&profile);
            panic!("chromium did not finish loading {url} within {BROWSER_TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let dom = std::fs::read_to_string(&out_path).unwrap_or_default();
    let stderr = std::fs::read_to_string(&err_path).unwrap_or_default();
    let _ = std::fs::remove_dir_all(&profile);
    assert!(
        status.success(),
        "chromium exited with {status}: {}",
        stderr.lines().rev().take(10).collect::<Vec<_>>().join("\n")
    );
    dom
}

async fn page_dom(browser: &str, base: &str, query: &str) -> String {
    let (browser, url) = (browser.to_owned(), format!("{base}/{query}"));
    tokio::task::spawn_blocking(move || dump_dom(&browser, &url))
        .await
        .expect("browser task")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_form_solves_a_gait_in_a_real_browser() {
    let Some(browser) = chromium("the_form_solves_a_gait_in_a_real_browser") else {
        return;
    };
    let base = server().await;
    let dom = page_dom(&browser, &base, "?step_length=0.73&speed=0.41&submit").await;
    assert!(
        dom.contains(r#"id="result" data-status="ok""#),
        "no answer shown: {}",
        dom[dom.find("id=\"result\"").unwrap_or(0)..]
            .chars()
            .take(300)
            .collect::<String>()
    );
    // The README's answer for this gait: P₀ and w₀ to every digit.
    assert!(dom.contains("0.20534798184572292"), "P₀ not shown");
    assert!(dom.contains("0.3692734287601749"), "w₀ not shown");
    // The four figures are inline.
    assert_eq!(dom.matches("<svg ").count(), 4);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_form_shows_why_a_gait_does_not_exist_in_a_real_browser() {
    let Some(browser) = chromium("the_form_shows_why_a_gait_does_not_exist_in_a_real_browser")
    else {
        return;
    };
    let base = server().await;
    let dom = page_dom(
        &browser,
        &base,
        "?half_angle=0.8&midstance_speed=0.9&submit",
    )
    .await;
    assert!(dom.contains(r#"data-status="problem""#), "no problem shown");
    assert!(
        dom.contains("takeoff_before_heel_strike"),
        "no reason shown"
    );
    assert!(dom.contains("The walker leaves the ground before heel-strike"));
    // The failed margins are marked.
    assert!(
        dom.contains(r#"class="failed" data-key="ground_force.before_heel_strike""#)
            || dom.contains(r#"data-key="ground_force.before_heel_strike" class="failed""#),
        "failed margin not marked"
    );
    // Invalid input: the pointer and the reason are shown.
    let dom = page_dom(&browser, &base, "?step_length=abc&speed=0.41&submit").await;
    assert!(dom.contains(r#"data-status="problem""#));
    assert!(dom.contains("/step_length"), "the pointer is not shown");
}

/// The plan the second form asks for, through the typed client: the walk of `steps` steps at
/// `speed` m/s with a curb of `curb` m under step `at` (1-based), on time, the step length
/// fixed at the nominal's, and the reacting walker's beside it.
async fn plan_by_client(
    base: &str,
    (speed, steps, curb, at): (f64, u32, f64, usize),
) -> HorizonOut {
    let api = Client::builder(base).build().expect("client");
    let units = Some(UnitsIn {
        leg_length_m: Some(1.0),
        ..UnitsIn::default()
    });
    let g = api
        .gait(&GaitRequest {
            human_speed_mps: Some(speed),
            units,
            ..GaitRequest::default()
        })
        .await
        .expect("the nominal gait");
    let mut terrain = vec![0.0; at];
    terrain[at - 1] = curb;
    api.plan_horizon(&PlanRequest {
        nominal: GaitIn {
            human_speed_mps: Some(speed),
            ..GaitIn::default()
        },
        units,
        measured_speed: g.midstance_speed,
        horizon: Some(steps),
        terrain_m: Some(terrain),
        arrival_time: Some(f64::from(steps) * g.step_time),
        limits: Some(LimitsIn {
            min_half_angle: Some(g.half_angle),
            max_half_angle: Some(g.half_angle),
            ..LimitsIn::default()
        }),
        compare: Some(Compare::Reactive),
        ..PlanRequest::default()
    })
    .await
    .expect("the plan")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_second_form_plans_a_walk_over_a_curb_and_draws_it_in_a_real_browser() {
    let Some(browser) =
        chromium("the_second_form_plans_a_walk_over_a_curb_and_draws_it_in_a_real_browser")
    else {
        return;
    };
    let base = server().await;
    let dom = page_dom(
        &browser,
        &base,
        "?plan_speed=1.2&plan_steps=12&plan_curb=0.05&plan_curb_step=6&plan_submit#plan",
    )
    .await;
    let at = dom.find(r#"id="plan-result""#).unwrap_or(0);
    assert!(
        dom.contains(r#"id="plan-result" data-status="ok""#),
        "no plan shown: {}",
        dom[at..].chars().take(400).collect::<String>()
    );
    // The numbers the page shows are the service's, to every digit.
    let p = plan_by_client(&base, (1.2, 12, 0.05, 6)).await;
    let reactive = p.reactive.as_ref().expect("the reactive plan");
    for (what, v) in [
        ("cost", p.plan.cost),
        ("reactive.cost", reactive.plan.cost),
        ("totals.time", p.plan.totals.time),
    ] {
        assert!(dom.contains(&format!(">{v}<")), "{what} = {v} not shown");
    }
    assert!(reactive.plan.cost > p.plan.cost);
    // The picture is drawn under the numbers: the four figures and the plan's.
    assert_eq!(dom.matches("<svg ").count(), 5);
    let picture = &dom[dom
        .find(r#"id="plan-picture""#)
        .expect("the picture's place")..];
    assert!(
        picture
            .trim_start_matches(r#"id="plan-picture">"#)
            .starts_with("<svg "),
        "{}",
        picture.chars().take(200).collect::<String>()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_second_form_shows_why_a_plan_cannot_be_made_in_a_real_browser() {
    let Some(browser) =
        chromium("the_second_form_shows_why_a_plan_cannot_be_made_in_a_real_browser")
    else {
        return;
    };
    let base = server().await;
    // A curb taller than a step is long.
    let dom = page_dom(&browser, &base, "?plan_curb=0.9&plan_submit").await;
    assert!(
        dom.contains(r#"id="plan-result" data-status="problem""#),
        "no problem shown"
    );
    assert!(dom.contains("step_too_steep"), "no reason shown");
    // Invalid input: the pointer is shown.
    let dom = page_dom(&browser, &base, "?plan_steps=0&plan_submit").await;
    assert!(dom.contains(r#"id="plan-result" data-status="problem""#));
    assert!(dom.contains("/horizon"), "the pointer is not shown");
    assert_eq!(
        dom.matches("<svg ").count(),
        4,
        "no picture for a refused plan"
    );
}

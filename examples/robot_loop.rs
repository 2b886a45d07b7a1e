//! A walking robot's step-to-step controller, as a program would write it: a simulated walker
//! (the solver's step map stands in for the robot) asks `POST /control` once a step, through
//! the typed client, where to put its foot and how hard to push off; at step 3 it is pushed.
//!
//! ```sh
//! cargo run --example robot_loop                          # starts a server of its own
//! cargo run --example robot_loop -- http://127.0.0.1:8080 # or asks a running one
//! ```
//!
//! It prints each step's measured speed, the push, the controls and the speed reached, and
//! exits 1 if the walker falls or does not come back to its gait.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use compass_gait::client::Client;
use compass_gait::gait::{Limits, Strategy, take_step};
use compass_gait::wire::{ControlOut, ControlRequest, GaitIn, GaitRequest, LimitsIn};

/// The steps walked, and the push: at mid-stance of `PUSH_AT` the speed jumps by `PUSH`.
const STEPS: usize = 8;
const PUSH_AT: usize = 3;
const PUSH: f64 = 0.2;

#[tokio::main(flavor = "current_thread")]
async fn main() -> ExitCode {
    let base = match std::env::args().nth(1) {
        Some(url) => url,
        None => serve().await,
    };
    let client = match Client::builder(&base)
        .timeout(Duration::from_millis(500))
        .build()
    {
        Ok(c) => c,
        Err(e) => {
            eprintln!("robot_loop: {e}");
            return ExitCode::FAILURE;
        }
    };
    match walk(&client).await {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("robot_loop: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Walks; whether the walker ends on its gait.
async fn walk(client: &Client) -> Result<bool, compass_gait::client::Error> {
    let nominal = GaitIn {
        human_speed_mps: Some(1.3),
        ..GaitIn::default()
    };
    let gait = client
        .gait(&GaitRequest {
            human_speed_mps: Some(1.3),
            ..GaitRequest::default()
        })
        .await?;
    let w0 = gait.midstance_speed;
    println!(
        "nominal gait (1.3 m/s): w₀ = {w0:.4}, θ₀ = {:.4}, P₀ = {:.4}\n",
        gait.half_angle, gait.push_off
    );
    println!("step  measured  push    θ       P       next    call");
    let mut w = w0;
    for k in 0..STEPS {
        let push = if k == PUSH_AT { PUSH } else { 0.0 };
        w += push;
        let request = ControlRequest {
            nominal: nominal.clone(),
            measured_speed: Some(w),
            strategy: Strategy::Optimal,
            limits: Some(LimitsIn {
                min_ground_force: Some(0.05),
                ..LimitsIn::default()
            }),
            ..ControlRequest::default()
        };
        let asked = Instant::now();
        let answer = client.control(&request).await;
        let took = asked.elapsed();
        let step = match answer {
            Ok(ControlOut::Step(step)) => step,
            Ok(ControlOut::Batch(_)) => unreachable!("one speed asked"),
            Err(e) => {
                println!("{k:>4}  {w:.4}    {push:+.2}   no step: {e}");
                return Ok(false);
            }
        };
        // The robot takes the step: here the model itself moves the walker.
        let Ok(taken) = take_step(w, step.half_angle, step.push_off, &Limits::NONE) else {
            println!("{k:>4}  {w:.4}    {push:+.2}   the walker fell taking the step");
            return Ok(false);
        };
        println!(
            "{k:>4}  {w:.4}    {push:+.2}   {:.4}  {:.4}  {:.4}  {:>4} µs",
            step.half_angle,
            step.push_off,
            taken.next_speed,
            took.as_micros()
        );
        w = taken.next_speed;
    }
    let home = (w - w0).abs() < 1e-9;
    println!("\nback on the gait: {home} (w = {w:.6}, w₀ = {w0:.6})");
    Ok(home)
}

/// A server of the example's own on 127.0.0.1:<free port>, its base URL.
async fn serve() -> String {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind a local port");
    let base = format!("http://{}", listener.local_addr().expect("address"));
    let config = compass_gait::config::Config::from_args::<&str>(&[]).expect("default config");
    tokio::spawn(compass_gait::run(listener, config, std::future::pending()));
    base
}

//! The README's examples are real: each `curl` block followed by a `json` block is run against
//! the service and its answer compared with the block.

use serde_json::Value;

use crate::helpers::Server;

/// (method, path, body, expected answer) of every example in the README.
fn examples() -> Vec<(String, String, Option<String>, Value)> {
    let readme = include_str!("../../README.md");
    let mut out = Vec::new();
    let mut lines = readme.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim() != "```sh" {
            continue;
        }
        let command: Vec<&str> = lines.by_ref().take_while(|l| l.trim() != "```").collect();
        let command = command.join(" ");
        let Some(rest) = command.trim().strip_prefix("curl -s ") else {
            continue;
        };
        if lines.peek().map(|l| l.trim()) != Some("```json") {
            continue;
        }
        lines.next();
        let json: Vec<&str> = lines.by_ref().take_while(|l| l.trim() != "```").collect();
        let expected: Value =
            serde_json::from_str(&json.join("\n")).expect("README json block parses");
        let url = rest
            .split_whitespace()
            .next()
            .expect("url")
            .trim_matches('\'');
        let path = url.trim_start_matches("localhost:8080").to_owned();
        let body = rest
            .split_once("-d '")
            .map(|(_, b)| b.trim_end().trim_end_matches('\'').to_owned());
        let method = if body.is_some() { "POST" } else { "GET" };
        out.push((method.to_owned(), path, body, expected));
    }
    out
}

/// Equal up to 1e-12 relative in every number, and equal in everything else.
fn same(a: &Value, b: &Value, at: &str) -> Result<(), String> {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (
                x.as_f64().unwrap_or(f64::NAN),
                y.as_f64().unwrap_or(f64::NAN),
            );
            if (x - y).abs() <= 1e-12 * x.abs().max(y.abs()) + 1e-300 {
                Ok(())
            } else {
                Err(format!("{at}: {x} vs {y}"))
            }
        }
        (Value::Object(x), Value::Object(y)) => {
            let (kx, ky): (Vec<_>, Vec<_>) = (x.keys().collect(), y.keys().collect());
            if kx != ky {
                return Err(format!("{at}: keys {kx:?} vs {ky:?}"));
            }
            x.iter()
                .try_for_each(|(k, v)| same(v, &y[k], &format!("{at}/{k}")))
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .try_for_each(|(i, (u, v))| same(u, v, &format!("{at}/{i}"))),
        _ if a == b => Ok(()),
        _ => Err(format!("{at}: {a} vs {b}")),
    }
}

#[tokio::test]
async fn every_readme_example_is_the_services_real_answer() {
    let examples = examples();
    assert!(
        examples.len() >= 6,
        "found only {} examples",
        examples.len()
    );
    let s = Server::start().await;
    for (method, path, body, expected) in examples {
        let answer = match (method.as_str(), body) {
            ("POST", Some(b)) => s.post_raw(&path, "application/json", b).await,
            _ => s.get(&path).await,
        };
        if let Err(e) = same(&answer.json, &expected, "") {
            panic!(
                "README example {method} {path} differs at {e}\nservice said: {}",
                answer.text
            );
        }
    }
}

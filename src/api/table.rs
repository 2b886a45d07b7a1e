//! `POST /control/table`.

use axum::Json;
use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};

use super::accept::Format;
use super::error::{ApiError, HeavyBodyErrors};
use super::extract::ApiJson;
use super::input::TableInput;
use super::state::AppState;
use super::state::blocking_with;
use crate::gait::table::control_table_until;
use crate::wire::{TableOut, TableRequest, TableRow};

/// A controller tabulated over evenly spaced measured speeds, as an embedded controller
/// interpolates it; each row has the step or the reason there is none. JSON, or CSV with
/// `Accept: text/csv`.
#[utoipa::path(
    post,
    path = "/control/table",
    tag = "control",
    description = "The controller's answer at `count` evenly spaced measured speeds from `from_speed` to `to_speed` (at most 10000 rows by default: `--max-table-rows`), each aimed at `target_speed`. In CSV the columns are the JSON row's keys; with `units`, the SI values follow as extra columns named by their keys.",
    request_body(content = TableRequest, examples(
        ("the switching controller" = (value = json!({"nominal": {"human_speed_mps": 1.3}, "from_speed": 0.1, "to_speed": 0.9, "count": 9}))),
    )),
    responses(
        (status = 200, description = "The table", content(
            (TableOut = "application/json"),
            (String = "text/csv; charset=utf-8", example = "measured_speed,ok,half_angle,...")
        )),
        HeavyBodyErrors,
    )
)]
pub async fn post_table(
    State(state): State<AppState>,
    format: Format,
    ApiJson(req): ApiJson<TableRequest>,
) -> Result<Response, ApiError> {
    let i = TableInput::try_from((req, &state.config))?;
    // The rows and their encoding (10000 rows of CSV take milliseconds) off the async runtime.
    blocking_with(move |cancel| {
        let c = &i.controller;
        let (ground, strategy, objective) = (&i.ground, i.strategy, i.objective);
        let answers = control_table_until(
            &c.nominal, &i.grid, i.target, ground, strategy, objective, &c.limits, cancel,
        )?;
        let height = ground.step_height().unwrap_or(0.0);
        let rows = i.grid.iter().zip(&answers);
        let rows = rows.map(|(&w, r)| TableRow::new(w, r, height, c.extras));
        let table = TableOut::new(i.target, rows.collect(), c.extras);
        Ok(match format {
            Format::Csv => (
                [(header::CONTENT_TYPE, Format::Csv.content_type())],
                table.csv(),
            )
                .into_response(),
            _ => Json(table).into_response(),
        })
    })
    .await
}

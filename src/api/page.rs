//! `GET /`: one self-contained HTML page (no external scripts, styles or fonts): what the
//! service is, the four figures inline, a form that solves a steady gait through `POST /gait`,
//! a second that plans a walk over a curb through `POST /gait` and `POST /control/plan` (its
//! numbers as JSON, its picture as SVG), and curl examples.

use std::sync::OnceLock;

use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};

use super::error::{ApiError, HeadErrors};
use super::state::blocking;
use crate::gait::figures::Figure;
use crate::plot;

/// The page, with a `<!-- figure:{name} -->` placeholder where each figure goes.
const TEMPLATE: &str = include_str!("page.html");

/// The page with the paper's figures in it, made once.
static PAGE: OnceLock<String> = OnceLock::new();

/// The page: the template with each figure's SVG in place of its placeholder.
///
/// # Errors
/// [`plot::PlotError`] if a figure cannot be drawn.
pub fn render() -> Result<String, plot::PlotError> {
    let mut page = TEMPLATE.to_owned();
    for figure in Figure::ALL {
        let svg = plot::paper_figure(figure)?;
        page = page.replace(&format!("<!-- figure:{} -->", figure.name()), &svg);
    }
    Ok(page)
}

/// The home page.
#[utoipa::path(get, path = "/", tag = "operations", description = "A self-contained HTML page: what the service does, the four figures inline, a form that solves a steady gait through `POST /gait`, a second that plans a walk over a curb through `POST /control/plan` and draws it, and curl examples.", responses(
    (status = 200, description = "An HTML page: the service, its figures, a steady-gait form and a curb-plan form", body = String, content_type = "text/html; charset=utf-8"),
    HeadErrors,
))]
pub async fn index() -> Result<Response, ApiError> {
    let page = match PAGE.get() {
        Some(page) => page,
        None => {
            let made = blocking(|| {
                render().map_err(|e| {
                    tracing::error!(error = %e, "drawing the page's figures failed");
                    ApiError::Internal
                })
            })
            .await?;
            PAGE.get_or_init(|| made)
        }
    };
    Ok((
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("text/html; charset=utf-8"),
        )],
        page.as_str(),
    )
        .into_response())
}

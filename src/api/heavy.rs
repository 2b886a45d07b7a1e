//! Admission of the heavy work: the slots it shares, the budget of answer bytes in flight,
//! and an answer that keeps both until its last byte has been handed to the connection.
//!
//! A heavy request (a table, a plan, a simulation, a figure, a long `/control` batch) is
//! admitted by [`Heavy::admit`] or shed at once with 503 and `Retry-After`:
//! - when every slot is taken (`--heavy-concurrency`), or
//! - when the answers of heavy requests not yet written out hold `--answer-budget-bytes` or
//!   more (clients that read slowly, or not at all, pin their answers until the write timeout).
//!
//! Its [`Slot`] is then held by the request, by its work off the runtime ([`super::blocking`]:
//! until the work stops, even when the request is abandoned), and by its answer ([`Slot::hold`]):
//! the answer's bytes count against the budget, and the slot stays taken, until the answer's
//! last chunk has been handed to the connection, or the connection drops. The answer is handed
//! out in copies of [`CHUNK`] bytes, so what the connection buffers (hyper keeps at most 16
//! chunks queued) never pins the whole answer: once the last chunk is out the answer is freed.

use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};

use axum::body::{Body, Bytes, HttpBody};
use axum::response::Response;
use http_body::{Frame, SizeHint};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

use super::error::ApiError;
use crate::config::Config;

/// The size of the copies an answer is handed to the connection in.
pub const CHUNK: usize = 64 * 1024;

/// The heavy group's admission: its slots, its answer budget, what a shed client is told.
/// Clones share them.
#[derive(Clone)]
pub struct Heavy {
    slots: Arc<Semaphore>,
    budget: Arc<Budget>,
    retry_after_s: u64,
    /// The request time limit: an admitted request's work is cancelled at its end.
    time_limit: Option<Duration>,
}

/// The answer bytes in flight, against their limit.
struct Budget {
    limit: usize,
    in_flight: AtomicUsize,
}

impl Budget {
    fn charge(&self, bytes: usize) {
        let now = self.in_flight.fetch_add(bytes, Ordering::Relaxed) + bytes;
        metrics::gauge!("compass_gait_answer_bytes_in_flight").set(now as f64);
    }

    fn release(&self, bytes: usize) {
        let now = self.in_flight.fetch_sub(bytes, Ordering::Relaxed) - bytes;
        metrics::gauge!("compass_gait_answer_bytes_in_flight").set(now as f64);
    }
}

impl Heavy {
    /// Admission with this many slots (at least 1), this budget of answer bytes in flight, and
    /// this `Retry-After` for the shed.
    #[must_use]
    pub fn new(slots: usize, answer_budget_bytes: usize, retry_after_s: u64) -> Self {
        Heavy {
            slots: Arc::new(Semaphore::new(slots.clamp(1, Semaphore::MAX_PERMITS))),
            budget: Arc::new(Budget {
                limit: answer_budget_bytes,
                in_flight: AtomicUsize::new(0),
            }),
            retry_after_s,
            time_limit: None,
        }
    }

    /// This admission, its requests' work given `limit` from admission to finish (then its
    /// token is cancelled, [`super::blocking_with`]).
    #[must_use]
    pub fn with_time_limit(mut self, limit: Duration) -> Self {
        self.time_limit = Some(limit);
        self
    }

    /// A slot for one heavy request, or the 503 that sheds it.
    ///
    /// # Errors
    /// [`ApiError::Overloaded`] when every slot is taken or the answer budget is spent; the
    /// shed are counted in `compass_gait_heavy_shed_total{cause}` (`slots`, `answer_bytes`).
    pub fn admit(&self) -> Result<Slot, ApiError> {
        if self.budget.in_flight.load(Ordering::Relaxed) >= self.budget.limit {
            metrics::counter!("compass_gait_heavy_shed_total", "cause" => "answer_bytes")
                .increment(1);
            return Err(ApiError::Overloaded(self.retry_after_s));
        }
        match self.slots.clone().try_acquire_owned() {
            Ok(permit) => Ok(Slot {
                inner: Arc::new(SlotInner {
                    _permit: permit,
                    budget: self.budget.clone(),
                }),
                deadline: self.time_limit.map(|limit| Instant::now() + limit),
            }),
            Err(_) => {
                metrics::counter!("compass_gait_heavy_shed_total", "cause" => "slots").increment(1);
                Err(ApiError::Overloaded(self.retry_after_s))
            }
        }
    }

    /// The answer bytes in flight now.
    #[must_use]
    pub fn answer_bytes_in_flight(&self) -> usize {
        self.budget.in_flight.load(Ordering::Relaxed)
    }
}

impl From<&Config> for Heavy {
    /// The admission `config` asks for, with slots of its own.
    fn from(config: &Config) -> Self {
        Heavy::new(
            config.heavy_concurrency(),
            config.answer_budget_bytes,
            config.retry_after_s,
        )
        .with_time_limit(config.request_timeout())
    }
}

/// One heavy request's share of the heavy group, taken by [`Heavy::admit`]; the slot is free
/// again once every clone is dropped.
#[derive(Clone)]
pub struct Slot {
    inner: Arc<SlotInner>,
    deadline: Option<Instant>,
}

struct SlotInner {
    _permit: OwnedSemaphorePermit,
    budget: Arc<Budget>,
}

impl Slot {
    /// When the request's time is up (admission plus the request time limit), if it has one.
    #[must_use]
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// `response` with its body holding this slot, and its size charged to the answer budget,
    /// until the last chunk of it has been handed to the connection or it is dropped.
    #[must_use]
    pub fn hold(self, response: Response) -> Response {
        let (parts, body) = response.into_parts();
        let charged = usize::try_from(body.size_hint().lower()).unwrap_or(usize::MAX);
        self.inner.budget.charge(charged);
        let held = Held {
            inner: body,
            pending: Bytes::new(),
            charged,
            slot: Some(self),
        };
        Response::from_parts(parts, Body::new(held))
    }
}

/// An answer's body that holds its slot and its charge, and hands its data out in copies of
/// at most [`CHUNK`] bytes.
struct Held {
    inner: Body,
    /// What is left of the inner body's current frame.
    pending: Bytes,
    charged: usize,
    /// Until released.
    slot: Option<Slot>,
}

impl Held {
    fn release(&mut self) {
        if let Some(slot) = self.slot.take() {
            slot.inner.budget.release(self.charged);
        }
    }
}

impl Drop for Held {
    fn drop(&mut self) {
        self.release();
    }
}

impl HttpBody for Held {
    type Data = Bytes;
    type Error = axum::Error;

    fn poll_frame(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, axum::Error>>> {
        let this = self.get_mut();
        loop {
            if !this.pending.is_empty() {
                let n = this.pending.len().min(CHUNK);
                let chunk = Bytes::copy_from_slice(&this.pending[..n]);
                let _ = this.pending.split_to(n);
                if this.pending.is_empty() && this.inner.is_end_stream() {
                    // The last chunk: the answer itself is no longer needed.
                    this.pending = Bytes::new();
                    this.inner = Body::empty();
                    this.release();
                }
                return Poll::Ready(Some(Ok(Frame::data(chunk))));
            }
            match std::task::ready!(Pin::new(&mut this.inner).poll_frame(cx)) {
                Some(Ok(frame)) => match frame.into_data() {
                    Ok(data) => this.pending = data,
                    Err(frame) => return Poll::Ready(Some(Ok(frame))),
                },
                other => {
                    this.release();
                    return Poll::Ready(other);
                }
            }
        }
    }

    fn is_end_stream(&self) -> bool {
        self.pending.is_empty() && self.inner.is_end_stream()
    }

    fn size_hint(&self) -> SizeHint {
        let mut hint = self.inner.size_hint();
        let pending = self.pending.len() as u64;
        hint.set_lower(hint.lower() + pending);
        if let Some(upper) = hint.upper() {
            hint.set_upper(upper + pending);
        }
        hint
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use http_body_util::BodyExt;

    #[tokio::test]
    async fn an_answer_holds_its_slot_and_its_bytes_until_its_last_chunk_is_taken() {
        let heavy = Heavy::new(1, 1 << 20, 7);
        let slot = heavy.admit().expect("a free slot");
        let answer = vec![b'x'; 3 * CHUNK + 5];
        let held = slot.hold(Response::new(Body::from(answer)));
        assert_eq!(heavy.answer_bytes_in_flight(), 3 * CHUNK + 5);
        assert!(matches!(heavy.admit(), Err(ApiError::Overloaded(7))));

        let mut body = held.into_body();
        assert_eq!(body.size_hint().exact(), Some(3 * CHUNK as u64 + 5));
        let mut sizes = Vec::new();
        while let Some(frame) = body.frame().await {
            let data = frame.expect("frame").into_data().expect("data");
            sizes.push(data.len());
            if sizes.len() < 4 {
                assert!(heavy.admit().is_err(), "released before the last chunk");
            }
        }
        assert_eq!(sizes, [CHUNK, CHUNK, CHUNK, 5]);
        assert_eq!(heavy.answer_bytes_in_flight(), 0);
        assert!(heavy.admit().is_ok(), "the slot was not released");
    }

    #[tokio::test]
    async fn a_dropped_answer_releases_its_slot_and_bytes() {
        let heavy = Heavy::new(1, 1 << 20, 1);
        let held = heavy
            .admit()
            .expect("slot")
            .hold(Response::new(Body::from(vec![0u8; 1000])));
        assert_eq!(heavy.answer_bytes_in_flight(), 1000);
        drop(held);
        assert_eq!(heavy.answer_bytes_in_flight(), 0);
        assert!(heavy.admit().is_ok());
    }

    #[tokio::test]
    async fn a_spent_answer_budget_sheds_though_slots_are_free() {
        let heavy = Heavy::new(4, 1000, 2);
        let big = heavy
            .admit()
            .expect("slot")
            .hold(Response::new(Body::from(vec![0u8; 1000])));
        assert!(matches!(heavy.admit(), Err(ApiError::Overloaded(2))));
        drop(big);
        let small = heavy
            .admit()
            .expect("slot")
            .hold(Response::new(Body::from(vec![0u8; 999])));
        assert!(heavy.admit().is_ok(), "under the budget");
        drop(small);
    }
}

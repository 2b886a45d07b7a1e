//! The accept loop: each TCP connection served as HTTP/1.1 by hyper, under the connection
//! limits a public service needs and `axum::serve` does not set (slow clients, "slowloris").
//!
//! - A client has [`Limits::header_read_timeout`] to send a request's head (request line and
//!   headers); a kept-alive connection waits for its next request no longer than that either
//!   (hyper arms the same timer when a connection goes idle). Then the connection is closed.
//!   A client that stalls in its body is answered 408 at the request timeout
//!   ([`crate::api::middleware::wrap`]).
//! - A write that a client does not take (it stopped reading, its receive window is shut)
//!   waits at most [`Limits::write_timeout`]; then the connection is closed. Any byte the
//!   client takes resets the wait, so a slow reader is served (`WriteTimeout` says how that
//!   is seen).
//! - At most [`Limits::max_connections`] connections are open at once: at the cap the loop
//!   stops accepting (new clients wait in the kernel's backlog) until one closes.
//! - On shutdown the listener is closed (new connections are refused), idle connections are
//!   closed, requests in flight finish (their connections close after the answer), for at most
//!   the grace period.

use std::future::Future;
use std::io;
use std::pin::{Pin, pin};
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;

use axum::Router;
use hyper::server::conn::http1;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use socket2::SockRef;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::Semaphore;
use tokio::time::{Instant, Sleep};

use crate::config::Config;

/// How long the loop waits before accepting again after an accept error such as `EMFILE`
/// (out of file descriptors): connections may close meanwhile.
const ACCEPT_BACKOFF: Duration = Duration::from_millis(100);

/// The connection-level limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// The longest wait for a request's head, and for the next request on an idle connection.
    pub header_read_timeout: Duration,
    /// Most connections open at once (at least 1).
    pub max_connections: usize,
    /// The longest a write may make no progress.
    pub write_timeout: Duration,
    /// After shutdown starts, how long requests in flight may take to finish.
    pub shutdown_grace: Duration,
}

impl Limits {
    /// The limits configured in `config`.
    #[must_use]
    pub fn from_config(config: &Config) -> Self {
        Limits {
            header_read_timeout: config.header_read_timeout(),
            max_connections: config.max_connections,
            write_timeout: config.write_timeout(),
            shutdown_grace: config.shutdown_grace(),
        }
    }
}

/// Serves `router` on `listener` under `limits` until `shutdown` completes; then stops
/// accepting (the listener is closed), lets the requests in flight finish, and returns once
/// every connection has closed or the grace period is over, whichever comes first.
pub async fn serve(
    listener: TcpListener,
    router: Router,
    limits: Limits,
    shutdown: impl Future<Output = ()>,
) {
    let mut http = http1::Builder::new();
    http.timer(TokioTimer::new())
        .header_read_timeout(limits.header_read_timeout)
        .keep_alive(true);
    let permits = Arc::new(Semaphore::new(
        limits.max_connections.clamp(1, Semaphore::MAX_PERMITS),
    ));
    let graceful = GracefulShutdown::new();
    let mut shutdown = pin!(shutdown);

    loop {
        // A connection's task holds a permit until the connection closes: at the cap, the
        // loop waits here instead of accepting.
        let permit = tokio::select! {
            biased;
            () = &mut shutdown => break,
            permit = permits.clone().acquire_owned() => match permit {
                Ok(permit) => permit,
                Err(_) => break, // never closed
            },
        };
        let stream = tokio::select! {
            biased;
            () = &mut shutdown => break,
            accepted = listener.accept() => match accepted {
                Ok((stream, _peer)) => stream,
                Err(e) if is_connection_error(&e) => continue,
                Err(e) => {
                    tracing::error!(error = %e, "accept failed; retrying shortly");
                    tokio::select! {
                        biased;
                        () = &mut shutdown => break,
                        () = tokio::time::sleep(ACCEPT_BACKOFF) => continue,
                    }
                }
            },
        };
        if let Err(e) = stream.set_nodelay(true) {
            tracing::debug!(error = %e, "could not set TCP_NODELAY");
        }
        let connection = http.serve_connection(
            TokioIo::new(WriteTimeout::new(stream, limits.write_timeout)),
            TowerToHyperService::new(router.clone()),
        );
        let connection = graceful.watch(connection);
        tokio::spawn(async move {
            if let Err(e) = connection.await {
                // A header-read timeout, a client gone mid-request, a malformed head: the
                // client's doing, and nothing for the server's log above debug.
                tracing::debug!(error = %e, "connection closed with an error");
            }
            drop(permit);
        });
    }

    drop(listener);
    tokio::select! {
        () = graceful.shutdown() => {}
        () = tokio::time::sleep(limits.shutdown_grace) => {
            tracing::warn!(
                grace_ms = limits.shutdown_grace.as_millis(),
                "grace period over: exiting with requests still in flight"
            );
        }
    }
}

/// Errors of one incoming connection (it went away before it was accepted), not of the
/// listener: accept again at once.
fn is_connection_error(e: &io::Error) -> bool {
    matches!(
        e.kind(),
        io::ErrorKind::ConnectionRefused
            | io::ErrorKind::ConnectionAborted
            | io::ErrorKind::ConnectionReset
    )
}

/// How often a stalled write looks at the socket itself for progress the kernel did not
/// report: a quarter of the write timeout, within these bounds.
const PROBE_MIN: Duration = Duration::from_millis(10);
const PROBE_MAX: Duration = Duration::from_millis(2500);

/// A connection whose writes fail with `TimedOut` once one has made no progress for `limit`
/// (the peer stopped reading); reads pass through.
///
/// Progress is any byte the kernel takes. Tokio learns that the socket is writable again only
/// when the kernel wakes the writer, which it does once about a third of the send buffer (up
/// to 4 MB) has drained: a steady reader slower than that third per `limit` would look stalled
/// while it reads. So while a write is stalled, every quarter of `limit` the socket is offered
/// the bytes directly (a non-blocking `send`, past tokio's readiness): if it takes any, that
/// is progress and the write goes on; if it takes none for `limit`, the client has stopped.
struct WriteTimeout {
    inner: TcpStream,
    limit: Duration,
    probe_every: Duration,
    /// Set while a write is stalled: since when, and the timer of the next look.
    stalled: Option<Stall>,
}

struct Stall {
    since: Instant,
    timer: Pin<Box<Sleep>>,
}

impl WriteTimeout {
    fn new(inner: TcpStream, limit: Duration) -> Self {
        WriteTimeout {
            inner,
            limit,
            probe_every: (limit / 4).clamp(PROBE_MIN, PROBE_MAX),
            stalled: None,
        }
    }

    /// The outcome of a write: progress ends a stall; no progress starts one (or goes on with
    /// it), looking at the socket with `probe` at each tick, and past the limit it is an error.
    fn watch(
        &mut self,
        cx: &mut Context<'_>,
        poll: Poll<io::Result<usize>>,
        probe: impl Fn(SockRef<'_>) -> io::Result<usize>,
    ) -> Poll<io::Result<usize>> {
        if poll.is_ready() {
            self.stalled = None;
            return poll;
        }
        let (limit, every) = (self.limit, self.probe_every);
        let stall = self.stalled.get_or_insert_with(|| {
            let now = Instant::now();
            Stall {
                since: now,
                timer: Box::pin(tokio::time::sleep_until(now + every.min(limit))),
            }
        });
        while stall.timer.as_mut().poll(cx).is_ready() {
            match probe(SockRef::from(&self.inner)) {
                Ok(n) => {
                    self.stalled = None;
                    return Poll::Ready(Ok(n));
                }
                Err(e) if e.kind() == io::ErrorKind::WouldBlock => {}
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Poll::Ready(Err(e)),
            }
            let now = Instant::now();
            let give_up = stall.since + limit;
            if now >= give_up {
                return Poll::Ready(Err(io::Error::new(
                    io::ErrorKind::TimedOut,
                    "the client took no bytes of the answer within the write timeout",
                )));
            }
            let next = (now + every).min(give_up);
            stall.timer.as_mut().reset(next);
        }
        Poll::Pending
    }
}

impl AsyncRead for WriteTimeout {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_read(cx, buf)
    }
}

impl AsyncWrite for WriteTimeout {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let poll = Pin::new(&mut self.inner).poll_write(cx, buf);
        self.watch(cx, poll, |socket| socket.send(buf))
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let poll = Pin::new(&mut self.inner).poll_write_vectored(cx, bufs);
        self.watch(cx, poll, |socket| socket.send_vectored(bufs))
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }

    // A TCP stream's flush and shutdown do not wait on the peer.
    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_flush(cx)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }
}

//! The accept loop: each TCP connection served as HTTP/1.1 by hyper, under the connection
//! limits a public service needs and `axum::serve` does not set (slow clients, "slowloris").
//!
//! - A client has [`Limits::header_read_timeout`] to send a request's head (request line and
//!   headers); a kept-alive connection waits for its next request no longer than that either
//!   (hyper arms the same timer when a connection goes idle). Then the connection is closed.
//!   A client that stalls in its body is answered 408 at the request timeout
//!   ([`crate::api::middleware::wrap`]).
//! - A write that a client does not take (it stopped reading, its receive window is shut)
//!   waits at most [`Limits::write_timeout`]; then the connection is closed. Any progress
//!   resets the wait, so a slow reader is served.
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
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::TcpListener;
use tokio::sync::Semaphore;
use tokio::time::Sleep;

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

/// A connection whose writes fail with `TimedOut` once one has made no progress for `limit`
/// (the peer stopped reading); reads pass through.
struct WriteTimeout<T> {
    inner: T,
    limit: Duration,
    /// Armed when a write first finds the socket full; cleared by any progress.
    stalled: Option<Pin<Box<Sleep>>>,
}

impl<T> WriteTimeout<T> {
    fn new(inner: T, limit: Duration) -> Self {
        WriteTimeout {
            inner,
            limit,
            stalled: None,
        }
    }

    /// The outcome of a write-side poll: progress disarms the timer; no progress arms it, and
    /// past the limit it is an error.
    fn watch<R>(&mut self, cx: &mut Context<'_>, poll: Poll<io::Result<R>>) -> Poll<io::Result<R>> {
        if poll.is_ready() {
            self.stalled = None;
            return poll;
        }
        let limit = self.limit;
        let timer = self
            .stalled
            .get_or_insert_with(|| Box::pin(tokio::time::sleep(limit)));
        match timer.as_mut().poll(cx) {
            Poll::Ready(()) => Poll::Ready(Err(io::Error::new(
                io::ErrorKind::TimedOut,
                "the client took no bytes of the answer within the write timeout",
            ))),
            Poll::Pending => Poll::Pending,
        }
    }
}

impl<T: AsyncRead + Unpin> AsyncRead for WriteTimeout<T> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_read(cx, buf)
    }
}

impl<T: AsyncWrite + Unpin> AsyncWrite for WriteTimeout<T> {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let poll = Pin::new(&mut self.inner).poll_write(cx, buf);
        self.watch(cx, poll)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let poll = Pin::new(&mut self.inner).poll_write_vectored(cx, bufs);
        self.watch(cx, poll)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let poll = Pin::new(&mut self.inner).poll_flush(cx);
        self.watch(cx, poll)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let poll = Pin::new(&mut self.inner).poll_shutdown(cx);
        self.watch(cx, poll)
    }
}

//! The listener: accepts connections (within the per-address limits), runs each through
//! russh with a sign-in timeout, and on SIGTERM, SIGINT or SIGHUP (the instructor's
//! terminal closed) tells every session the server is stopping, waits for them to save,
//! and returns.

use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use russh::Disconnect;
use russh::server::Config;
use tokio::net::{TcpListener, TcpStream};
use tokio::signal::unix::{SignalKind, signal};

use super::handler::Connection;
use super::shared::Shared;

/// How long the sessions have to save and say goodbye when the server stops.
const STOP_WAIT: Duration = Duration::from_secs(15);

/// Serves on `listener` until SIGTERM, SIGINT or SIGHUP; then every session is stopped.
pub async fn serve(
    listener: TcpListener,
    config: Arc<Config>,
    shared: Arc<Shared>,
) -> Result<(), String> {
    let mut term = signal(SignalKind::terminate()).map_err(|e| e.to_string())?;
    let mut int = signal(SignalKind::interrupt()).map_err(|e| e.to_string())?;
    let mut hup = signal(SignalKind::hangup()).map_err(|e| e.to_string())?;
    let why = loop {
        tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((socket, peer)) => admit(socket, peer, &config, &shared),
                Err(e) => shared.log.line(format_args!("accept failed: {e}")),
            },
            _ = term.recv() => break "SIGTERM",
            _ = int.recv() => break "SIGINT",
            _ = hup.recv() => break "SIGHUP",
        }
    };
    drop(listener);
    shared.log.line(format_args!(
        "{why}: stopping; telling {} sessions",
        shared.seats_open()
    ));
    shared.stop_all();
    let began = Instant::now();
    while shared.seats_open() > 0 && began.elapsed() < STOP_WAIT {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    match shared.seats_open() {
        0 => shared.log.line("stopped: every session saved"),
        n => shared
            .log
            .line(format_args!("stopped with {n} sessions still saving")),
    }
    Ok(())
}

/// Whether a connection's error says more than that the client went away (the end of the
/// connection is logged anyway).
fn worth_logging(e: &russh::Error) -> bool {
    !matches!(e, russh::Error::Disconnect | russh::Error::HUP)
        && !matches!(e, russh::Error::IO(io) if io.kind() == std::io::ErrorKind::UnexpectedEof)
}

/// One accepted connection: refused by the limits, or run.
fn admit(socket: TcpStream, peer: SocketAddr, config: &Arc<Config>, shared: &Arc<Shared>) {
    let number = shared.number();
    if let Err(why) = shared.connect(peer.ip()) {
        shared
            .log
            .line(format_args!("#{number} refused {peer}: {why}"));
        return;
    }
    shared
        .log
        .line(format_args!("#{number} connection from {peer}"));
    let _ = socket.set_nodelay(true);
    let signed_in = Arc::new(AtomicBool::new(false));
    let handler = Connection::new(shared.clone(), number, peer, signed_in.clone());
    let (config, limit) = (config.clone(), shared.settings.limits.auth_timeout);
    let log = shared.log.clone();
    tokio::spawn(async move {
        let began = tokio::time::Instant::now();
        // The SSH greeting is read inside `run_stream`: a client that sends nothing
        // meets the sign-in timeout there.
        let session =
            match tokio::time::timeout(limit, russh::server::run_stream(config, socket, handler))
                .await
            {
                Ok(Ok(session)) => session,
                Ok(Err(e)) => return log.line(format_args!("#{number} {peer}: {e}")),
                Err(_) => {
                    return log.line(format_args!(
                        "#{number} {peer}: no SSH greeting in {}s",
                        limit.as_secs()
                    ));
                }
            };
        let handle = session.handle();
        let timer_log = log.clone();
        let timer = tokio::spawn(async move {
            tokio::time::sleep_until(began + limit).await;
            if !signed_in.load(Ordering::SeqCst) {
                timer_log.line(format_args!(
                    "#{number} {peer}: not signed in after {}s, disconnected",
                    limit.as_secs()
                ));
                let _ = handle
                    .disconnect(
                        Disconnect::ByApplication,
                        "gimbal: sign-in took too long".into(),
                        String::new(),
                    )
                    .await;
            }
        });
        match session.await {
            Err(e) if worth_logging(&e) => log.line(format_args!("#{number} {peer}: {e}")),
            _ => {}
        }
        timer.abort();
    });
}

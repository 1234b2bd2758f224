//! Binding and serving: one tokio runtime on its own thread, an accept loop
//! that bounds the open connections ([`ServeLimits::connections`]; one over
//! the cap gets a JSON `busy` answer and is closed), hyper's HTTP/1 with a
//! header-read timeout (a client that sends its headers slowly is cut off),
//! a write timeout on every socket (a client that stops reading cannot hold
//! its connection), and the routes of `routes.rs`.
//!
//! [`Server::start`] returns once the socket is bound, so tests start a
//! server in-process on port 0 and read its address; [`serve`] is the
//! command: it prints the URL and serves until killed.

use super::catalog::Catalog;
use super::queue::RunQueue;
use super::routes::{router, AppState};
use anyhow::Context as _;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::sync::atomic::AtomicU64;
use std::sync::Arc;
use std::time::Duration;
use tokio::io::AsyncWriteExt as _;
use tokio::sync::Semaphore;

/// The bounds that keep a server safe to leave running.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ServeLimits {
    /// Runs at once (default: the number of cores).
    pub runs: usize,
    /// Runs waiting for a permit beyond those; more are refused (default 16).
    pub queue: usize,
    /// Largest request body (bytes, default 2 MiB: a scene of a few
    /// thousand boards; `run` reads up to `MAX_SCENE_BYTES` from a file).
    pub body_bytes: usize,
    /// Open connections at once (default 256).
    pub connections: usize,
    /// Time to send a request's headers (default 10 s).
    pub header_timeout: Duration,
    /// Time to send a request's body (default 10 s).
    pub body_timeout: Duration,
    /// Longest a write may wait for the client to read (default 10 s).
    pub write_timeout: Duration,
    /// Time budget of an edit's analytic run or a results zip (default 20 s).
    pub analytic_budget: Duration,
    /// Time budget of an engine run (default 600 s; the scene limits
    /// bound its steps before it starts).
    pub engine_budget: Duration,
}

impl Default for ServeLimits {
    fn default() -> Self {
        Self {
            runs: std::thread::available_parallelism().map_or(1, |n| n.get()),
            queue: 16,
            body_bytes: 2 * 1024 * 1024,
            connections: 256,
            header_timeout: Duration::from_secs(10),
            body_timeout: Duration::from_secs(10),
            write_timeout: Duration::from_secs(10),
            analytic_budget: Duration::from_secs(20),
            engine_budget: Duration::from_secs(600),
        }
    }
}

/// What `benchdragon serve` was asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct ServeOptions {
    /// Scene files and folders of scene files offered on the page.
    pub scenes: Vec<PathBuf>,
    /// Address to bind (default 127.0.0.1: only this machine).
    pub host: IpAddr,
    /// Port (0: a free one).
    pub port: u16,
    /// The bounds.
    pub limits: ServeLimits,
}

impl Default for ServeOptions {
    fn default() -> Self {
        Self {
            scenes: Vec::new(),
            host: IpAddr::V4(Ipv4Addr::LOCALHOST),
            port: 0,
            limits: ServeLimits::default(),
        }
    }
}

/// A running server; dropping it stops it.
#[derive(Debug)]
pub struct Server {
    addr: SocketAddr,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Server {
    /// Binds and starts serving on a thread of its own.
    pub fn start(options: ServeOptions) -> anyhow::Result<Self> {
        let catalog = Catalog::from_args(&options.scenes)?;
        let limits = options.limits;
        let listener = std::net::TcpListener::bind((options.host, options.port))
            .with_context(|| format!("--host {} --port {}: cannot listen there", options.host, options.port))?;
        listener
            .set_nonblocking(true)
            .context("setting up the listening socket")?;
        let addr = listener.local_addr().context("reading the listening address")?;
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .max_blocking_threads(limits.runs + 4)
            .thread_name("benchdragon-serve")
            .build()
            .context("starting the server's runtime")?;
        let state = Arc::new(AppState {
            catalog,
            queue: RunQueue::new(limits.runs, limits.queue).context("starting the run pools")?,
            limits,
            anonymous: AtomicU64::new(0),
        });
        let (stop, stopped) = tokio::sync::oneshot::channel();
        let thread = std::thread::Builder::new()
            .name("benchdragon-serve".into())
            .spawn(move || {
                runtime.block_on(async move {
                    match tokio::net::TcpListener::from_std(listener) {
                        Ok(listener) => accept_loop(listener, state, stopped).await,
                        Err(e) => eprintln!("benchdragon serve: the listening socket failed: {e}"),
                    }
                });
                runtime.shutdown_timeout(Duration::from_secs(1));
            })
            .context("starting the server's thread")?;
        Ok(Self {
            addr,
            stop: Some(stop),
            thread: Some(thread),
        })
    }

    /// The bound address.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The page's URL.
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr)
    }

    /// Serves until the process ends.
    pub fn wait(mut self) {
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// `benchdragon serve`: starts the server, prints its URL, serves.
pub fn serve(options: ServeOptions) -> anyhow::Result<()> {
    let server = Server::start(options)?;
    println!("benchdragon serve: open {}", server.url());
    server.wait();
    Ok(())
}

async fn accept_loop(
    listener: tokio::net::TcpListener,
    state: Arc<AppState>,
    mut stopped: tokio::sync::oneshot::Receiver<()>,
) {
    let limits = state.limits;
    let app = router(state);
    let open = Arc::new(Semaphore::new(limits.connections));
    loop {
        let stream = tokio::select! {
            _ = &mut stopped => return,
            r = listener.accept() => match r {
                Ok((stream, _)) => stream,
                // Out of descriptors, say: wait, then accept again.
                Err(_) => {
                    tokio::time::sleep(Duration::from_millis(20)).await;
                    continue;
                }
            },
        };
        let _ = stream.set_nodelay(true);
        let Ok(permit) = Arc::clone(&open).try_acquire_owned() else {
            tokio::spawn(refuse(stream, limits));
            continue;
        };
        let mut io = tokio_io_timeout::TimeoutStream::new(stream);
        io.set_write_timeout(Some(limits.write_timeout));
        let io = TokioIo::new(Box::pin(io));
        let service = TowerToHyperService::new(app.clone());
        tokio::spawn(async move {
            let _permit = permit;
            let mut http = hyper::server::conn::http1::Builder::new();
            http.timer(TokioTimer::new()).header_read_timeout(limits.header_timeout);
            let _ = http.serve_connection(io, service).await;
        });
    }
}

/// Answers a connection over the cap with a JSON `busy` error and closes it.
async fn refuse(mut stream: tokio::net::TcpStream, limits: ServeLimits) {
    let body = serde_json::json!({
        "error": format!("the server has {} connections open (its limit); try again shortly", limits.connections),
        "kind": "busy",
    })
    .to_string();
    let reply = format!(
        "HTTP/1.1 503 Service Unavailable\r\ncontent-type: application/json\r\ncontent-length: {}\r\nconnection: close\r\n\r\n{body}",
        body.len()
    );
    let _ = tokio::time::timeout(Duration::from_secs(1), stream.write_all(reply.as_bytes())).await;
}

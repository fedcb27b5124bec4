//! Bounded, deadlined engine replies (docs/reliability.md §2): what the agent accepts from an
//! engine child or a TCP server, and how it reads it.
//!
//! Every reply is one line of JSON (docs/scasp-engine.md §5.6). The clients ([`super::pipe`],
//! [`super::tcp`]) read it through the functions here, which enforce [`ReplyLimits`]:
//!
//! - **Bytes.** A line longer than [`ReplyLimits::max_reply_bytes`] is refused as soon as
//!   that many bytes have arrived without a newline (the buffer never grows past the bound),
//!   and the bytes read while waiting for one reply (stale lines of older requests included)
//!   are bounded by the same figure.
//! - **Nesting.** Before any parse, one iterative pass over the bytes measures the nesting
//!   depth of arrays and objects outside strings ([`json_depth`]); a reply deeper than
//!   [`ReplyLimits::max_depth`] is refused. The recursive serde parse after it therefore
//!   never recurses past the bound; replies deeper than serde_json's own limit (128) are
//!   parsed on a thread whose stack is sized for the bound.
//! - **Text.** A reply that is not UTF-8 or not JSON is refused with the offset or the
//!   parser's message and the first bytes of the line.
//! - **Time.** Every read has an absolute deadline (the query's timeout plus
//!   [`ReplyLimits::grace`], or the load and facts deadlines), checked between reads: a
//!   peer that trickles one byte a second does not extend it.
//!
//! A refused reply is a [`ReplyFault`] inside [`CoreError::BadReply`], an engine failure
//! ([`CoreError::is_engine_failure`]): the agent holds a safe state and restarts the engine.

use std::time::Duration;

use crate::error::CoreError;

/// Default bound on one reply: 64 MiB (docs/reliability.md §2.1).
pub const DEFAULT_MAX_REPLY_BYTES: usize = 64 << 20;

/// Default bound on the nesting of one reply: 1,000 levels of arrays and objects. The
/// deepest reply of the five bundled missions (sliced and `--no-slice`) nests 33 levels (a
/// compact justification tree adds two per proof level), so the default leaves a margin of
/// 30 (docs/reliability.md §2.1).
pub const DEFAULT_MAX_REPLY_DEPTH: usize = 1000;

/// Default grace added to a request's own time limit to get its client deadline.
pub const DEFAULT_GRACE: Duration = Duration::from_millis(3000);

/// Default time limit of a `load` (compiling a program; the grace is added).
pub const DEFAULT_LOAD_TIMEOUT: Duration = Duration::from_secs(20);

/// Default time limit of a `facts` request (the grace is added); the CLI sets it to the
/// query's `--timeout-ms`.
pub const DEFAULT_FACTS_TIMEOUT: Duration = Duration::from_secs(5);

/// The bounds every engine reply must keep (docs/reliability.md §2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReplyLimits {
    /// Longest reply line, and most bytes read while waiting for one reply.
    pub max_reply_bytes: usize,
    /// Deepest nesting of arrays and objects in a reply.
    pub max_depth: usize,
    /// Added to each request's time limit to get its client deadline.
    pub grace: Duration,
    /// Time limit of a `load` (and of the `auth` and reloads of a reconnect).
    pub load_timeout: Duration,
    /// Time limit of a `facts` request.
    pub facts_timeout: Duration,
}

impl Default for ReplyLimits {
    fn default() -> Self {
        ReplyLimits {
            max_reply_bytes: DEFAULT_MAX_REPLY_BYTES,
            max_depth: DEFAULT_MAX_REPLY_DEPTH,
            grace: DEFAULT_GRACE,
            load_timeout: DEFAULT_LOAD_TIMEOUT,
            facts_timeout: DEFAULT_FACTS_TIMEOUT,
        }
    }
}

impl ReplyLimits {
    /// The client deadline of a query with the engine-side time limit `timeout`.
    pub fn query_deadline(&self, timeout: Duration) -> Duration {
        timeout.saturating_add(self.grace)
    }

    /// The client deadline of a `facts` request.
    pub fn facts_deadline(&self) -> Duration {
        self.facts_timeout.saturating_add(self.grace)
    }

    /// The client deadline of a `load` request.
    pub fn load_deadline(&self) -> Duration {
        self.load_timeout.saturating_add(self.grace)
    }
}

/// Why a reply was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ReplyFault {
    /// A line grew past the bound without a newline.
    #[error("a reply line longer than {limit} bytes (--max-reply-bytes)")]
    TooLong {
        /// The bound, bytes.
        limit: usize,
    },
    /// More bytes than the bound arrived while waiting for one reply.
    #[error("more than {limit} bytes arrived without the reply (--max-reply-bytes)")]
    TooMuch {
        /// The bound, bytes.
        limit: usize,
    },
    /// The line buffer could not grow (a bound larger than the memory at hand).
    #[error("no memory for a reply line of {bytes} bytes (lower --max-reply-bytes)")]
    NoMemory {
        /// The size asked for, bytes.
        bytes: usize,
    },
    /// Arrays and objects nested past the bound.
    #[error("a reply nested deeper than {limit} levels (--max-reply-depth)")]
    TooDeep {
        /// The bound, levels.
        limit: usize,
    },
    /// Bytes that are not UTF-8.
    #[error("a reply that is not UTF-8 (invalid byte at offset {offset}): {excerpt}")]
    NotUtf8 {
        /// Offset of the first invalid byte.
        offset: usize,
        /// The start of the line, lossily decoded.
        excerpt: String,
    },
    /// Text that is not JSON, or JSON that is not a reply.
    #[error("a reply that is not protocol JSON ({message}): {excerpt}")]
    NotJson {
        /// The parser's message.
        message: String,
        /// The start of the line.
        excerpt: String,
    },
}

impl ReplyFault {
    /// The fault as the engine failure of request `during`.
    pub fn during(self, during: &str) -> CoreError {
        CoreError::BadReply {
            during: during.to_string(),
            fault: self,
        }
    }
}

/// At most 200 characters of `bytes`, lossily decoded, for messages.
pub fn excerpt(bytes: &[u8]) -> String {
    let head = &bytes[..bytes.len().min(200)];
    let mut s = String::from_utf8_lossy(head).into_owned();
    if bytes.len() > head.len() {
        s.push('…');
    }
    s
}

/// What one step of reading a line found.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Take {
    /// The line is complete (the newline consumed, not kept).
    Line,
    /// More bytes are needed.
    More,
}

/// The reply line being read and the bytes read so far for the current reply.
#[derive(Debug, Default)]
pub(crate) struct LineReader {
    /// The line so far (without its newline).
    pub line: Vec<u8>,
    /// Bytes consumed for the reply now awaited (all lines).
    total: usize,
}

/// A reused line buffer larger than this is given back after a reply.
const KEEP_LINE: usize = 1 << 20;

impl LineReader {
    /// Starts waiting for a new reply: the byte count starts again.
    pub fn begin_reply(&mut self) {
        self.total = 0;
        self.line.clear();
        if self.line.capacity() > KEEP_LINE {
            self.line = Vec::new();
        }
    }

    /// Starts the next line of the same reply.
    pub fn next_line(&mut self) {
        self.line.clear();
    }

    /// Takes the bytes of `chunk` up to and including the first newline. Returns how many
    /// bytes were consumed and whether the line is complete.
    ///
    /// # Errors
    /// [`ReplyFault::TooLong`] / [`ReplyFault::TooMuch`] when the bytes pass the bound (the
    /// buffer is not grown past it).
    pub fn take(&mut self, chunk: &[u8], limit: usize) -> Result<(usize, Take), ReplyFault> {
        let (n, found) = match chunk.iter().position(|&b| b == b'\n') {
            Some(i) => (i + 1, true),
            None => (chunk.len(), false),
        };
        let body = if found { n - 1 } else { n };
        if self.line.len().saturating_add(body) > limit {
            return Err(ReplyFault::TooLong { limit });
        }
        self.total = self.total.saturating_add(n);
        if self.total > limit.saturating_add(1) {
            return Err(ReplyFault::TooMuch { limit });
        }
        let need = self.line.len() + body;
        if need > self.line.capacity() {
            // Past 1 MiB, one allocation of the whole bound instead of a doubling chain: the
            // pages are touched only as bytes arrive, so the resident memory is the line's
            // own length, and no chain of freed smaller buffers stays behind in the
            // allocator. An allocation that fails is a fault, not an abort.
            let whole =
                need > KEEP_LINE && self.line.try_reserve_exact(limit - self.line.len()).is_ok();
            if !whole && self.line.try_reserve(body).is_err() {
                return Err(ReplyFault::NoMemory { bytes: need });
            }
        }
        self.line.extend_from_slice(&chunk[..body]);
        Ok((n, if found { Take::Line } else { Take::More }))
    }
}

/// The deepest nesting of arrays and objects in `bytes` (JSON text), outside strings, or
/// `limit + 1` as soon as it passes `limit`. One pass, no recursion.
pub fn json_depth(bytes: &[u8], limit: usize) -> usize {
    let mut depth = 0usize;
    let mut max = 0usize;
    let mut in_str = false;
    let mut escaped = false;
    for &b in bytes {
        if in_str {
            if escaped {
                escaped = false;
            } else if b == b'\\' {
                escaped = true;
            } else if b == b'"' {
                in_str = false;
            }
            continue;
        }
        match b {
            b'"' => in_str = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > max {
                    max = depth;
                    if max > limit {
                        return max;
                    }
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    max
}

/// Nesting up to which a parse runs on the calling thread (serde_json's own default limit
/// is 128; every frame of it fits a default stack many times over).
const SHALLOW: usize = 100;

/// Stack per level of nesting for deeper parses (generous for unoptimized builds).
const STACK_PER_LEVEL: usize = 16 << 10;

/// Parses one reply line into `T` within `limits`: UTF-8, then the nesting bound, then the
/// parse (on a thread with a stack sized for the nesting when it is deeper than
/// [`SHALLOW`]).
///
/// # Errors
/// A [`ReplyFault`] naming what was wrong.
pub fn parse_reply<T>(line: &[u8], limits: &ReplyLimits) -> Result<T, ReplyFault>
where
    T: serde::de::DeserializeOwned + Send,
{
    let text = std::str::from_utf8(line).map_err(|e| ReplyFault::NotUtf8 {
        offset: e.valid_up_to(),
        excerpt: excerpt(line),
    })?;
    let depth = json_depth(line, limits.max_depth);
    if depth > limits.max_depth {
        return Err(ReplyFault::TooDeep {
            limit: limits.max_depth,
        });
    }
    let parse = || -> Result<T, ReplyFault> {
        let mut de = serde_json::Deserializer::from_str(text);
        de.disable_recursion_limit();
        let not_json = |e: serde_json::Error| ReplyFault::NotJson {
            message: e.to_string(),
            excerpt: excerpt(line),
        };
        let v = T::deserialize(&mut de).map_err(not_json)?;
        de.end().map_err(not_json)?;
        Ok(v)
    };
    if depth <= SHALLOW {
        return parse();
    }
    let stack = (2 << 20) + depth.saturating_mul(STACK_PER_LEVEL);
    std::thread::scope(|s| {
        match std::thread::Builder::new()
            .name("vecsra-reply".into())
            .stack_size(stack)
            .spawn_scoped(s, parse)
        {
            Ok(h) => h.join().unwrap_or_else(|_| {
                Err(ReplyFault::NotJson {
                    message: "the parser thread failed".into(),
                    excerpt: excerpt(line),
                })
            }),
            Err(e) => Err(ReplyFault::NotJson {
                message: format!("cannot start a parser thread: {e}"),
                excerpt: excerpt(line),
            }),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::Value;

    fn limits(bytes: usize, depth: usize) -> ReplyLimits {
        ReplyLimits {
            max_reply_bytes: bytes,
            max_depth: depth,
            ..ReplyLimits::default()
        }
    }

    #[test]
    fn depth_counts_only_outside_strings() {
        assert_eq!(json_depth(br#"{"a":[1,[2]],"b":"[[[[{{"}"#, 100), 3);
        assert_eq!(json_depth(br#""\"[[""#, 100), 0);
        assert_eq!(json_depth(br#"["\\",[["#, 100), 3);
        // stops early
        assert_eq!(json_depth(&b"[".repeat(1_000_000), 10), 11);
    }

    #[test]
    fn a_line_is_cut_at_its_newline_and_bounded() {
        let mut r = LineReader::default();
        r.begin_reply();
        assert_eq!(r.take(b"abc", 8).unwrap(), (3, Take::More));
        assert_eq!(r.take(b"de\nfg", 8).unwrap(), (3, Take::Line));
        assert_eq!(r.line, b"abcde");
        r.next_line();
        // exactly at the bound is fine, one more byte is not
        assert_eq!(r.take(b"12\n", 8).unwrap(), (3, Take::Line));
        r.begin_reply();
        assert_eq!(r.take(b"12345678\n", 8).unwrap().1, Take::Line);
        r.begin_reply();
        assert_eq!(
            r.take(b"123456789", 8).unwrap_err(),
            ReplyFault::TooLong { limit: 8 }
        );
        assert!(r.line.len() <= 8);
        // many short stale lines count against the reply's total
        r.begin_reply();
        let mut err = None;
        for _ in 0..10 {
            match r.take(b"abc\n", 8) {
                Ok(_) => r.next_line(),
                Err(e) => {
                    err = Some(e);
                    break;
                }
            }
        }
        assert_eq!(err, Some(ReplyFault::TooMuch { limit: 8 }));
    }

    #[test]
    fn replies_within_the_bounds_parse() {
        let v: Value = parse_reply(br#"{"id":1,"ok":true}"#, &limits(100, 10)).unwrap();
        assert_eq!(v["id"], 1);
        // deeper than serde_json's 128, within a raised bound: parsed on a sized stack
        let depth = 5000;
        let line = format!("{}{}", "[".repeat(depth), "]".repeat(depth));
        let v: Value = parse_reply(line.as_bytes(), &limits(1 << 20, depth)).unwrap();
        std::mem::forget(v); // dropping a 5000-deep Value recurses
    }

    proptest::proptest! {
        /// Any bytes, cut into any chunks: the line never passes the bound, and parsing
        /// whatever line comes out never panics.
        #[test]
        fn any_bytes_stay_within_the_bounds(
            bytes in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..400),
            cut in 1usize..50,
            limit in 16usize..200,
        ) {
            let mut r = LineReader::default();
            r.begin_reply();
            let lim = limits(limit, 8);
            let mut at = 0;
            while at < bytes.len() {
                let end = (at + cut).min(bytes.len());
                match r.take(&bytes[at..end], limit) {
                    Ok((n, t)) => {
                        proptest::prop_assert!(n >= 1 && n <= end - at);
                        at += n;
                        if t == Take::Line {
                            let _ = parse_reply::<Value>(&r.line, &lim);
                            r.next_line();
                        }
                    }
                    Err(_) => break,
                }
                proptest::prop_assert!(r.line.len() <= limit);
            }
            let _ = parse_reply::<Value>(&bytes, &lim);
        }

        /// Nesting built from brackets: refused exactly when deeper than the bound.
        #[test]
        fn nesting_is_refused_exactly_past_the_bound(depth in 1usize..300, bound in 8usize..200) {
            let line = format!("{}{}", "[".repeat(depth), "]".repeat(depth));
            let r = parse_reply::<Value>(line.as_bytes(), &limits(1 << 20, bound));
            proptest::prop_assert_eq!(r.is_err(), depth > bound);
        }
    }

    #[test]
    fn faults_are_named() {
        let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
        assert_eq!(
            parse_reply::<Value>(deep.as_bytes(), &ReplyLimits::default()).unwrap_err(),
            ReplyFault::TooDeep { limit: 1000 }
        );
        match parse_reply::<Value>(b"{\"id\":1,\"x\":\"\xff\xfe\"}", &ReplyLimits::default()) {
            Err(ReplyFault::NotUtf8 { offset, .. }) => assert_eq!(offset, 13),
            other => panic!("{other:?}"),
        }
        match parse_reply::<Value>(b"garbage {{", &ReplyLimits::default()) {
            Err(ReplyFault::NotJson { excerpt, .. }) => assert_eq!(excerpt, "garbage {{"),
            other => panic!("{other:?}"),
        }
        let e = ReplyFault::TooDeep { limit: 7 }.during("query");
        assert!(e.is_engine_failure());
        assert!(e.to_string().contains("deeper than 7"), "{e}");
    }
}

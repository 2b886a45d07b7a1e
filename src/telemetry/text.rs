//! The text log line: tracing-subscriber's default line (its `Full` format, without the
//! target, as the service configures it) without colour, byte for byte, written without that
//! formatter's general machinery.
//!
//! A line is `2026-12-22T13:48:37.123456Z  INFO request{method=POST uri=/gait
//! request_id="7"}: finished processing request latency=12 μs status=200`: the UTC time to the
//! microsecond, the level padded to five, each span of the event's scope from the root with
//! its fields, then the event's fields, the message first and unnamed.
//!
//! tracing-subscriber writes each piece of it through `nu_ansi_term` styles (about ten a
//! line, each a formatting call even with colour off), the time through `core::fmt` field by
//! field, and the fields through one `write!` of three pieces each. [`TextLine`] writes the
//! time and the level from digits and static strings, the spans' names and stored fields as
//! they are, and [`TextFields`] (the fields of spans and events) the same text with one
//! formatting call a field. With colour on (a person at a terminal) both hand the line to
//! tracing-subscriber's own formatter; the unit tests hold every other line to
//! tracing-subscriber's, byte for byte.

use std::fmt::{self, Write as _};

use tracing::field::{Field, Visit};
use tracing_subscriber::field::RecordFields;
use tracing_subscriber::fmt::format::{DefaultFields, Format, Full, Writer};
use tracing_subscriber::fmt::time::{FormatTime, SystemTime};
use tracing_subscriber::fmt::{FmtContext, FormatEvent, FormatFields, FormattedFields};
use tracing_subscriber::registry::LookupSpan;

/// The text line's event formatter: tracing-subscriber's default line without the target.
/// See the module's docs.
pub struct TextLine {
    /// tracing-subscriber's own formatter, for the lines this one does not write.
    stock: Format<Full, SystemTime>,
}

impl TextLine {
    /// The formatter of the service's text line.
    #[must_use]
    pub fn new() -> Self {
        Self {
            stock: Format::default().with_target(false),
        }
    }
}

impl Default for TextLine {
    fn default() -> Self {
        Self::new()
    }
}

impl<S, N> FormatEvent<S, N> for TextLine
where
    S: tracing::Subscriber + for<'a> LookupSpan<'a>,
    N: for<'a> FormatFields<'a> + 'static,
{
    fn format_event(
        &self,
        ctx: &FmtContext<'_, S, N>,
        mut writer: Writer<'_>,
        event: &tracing::Event<'_>,
    ) -> fmt::Result {
        // Colour is tracing-subscriber's to write. (A `log` record's metadata, as tracing-log
        // normalises it, differs in its target, which this line does not show, not in its
        // level; its `log.` fields are left out below, as tracing-subscriber leaves them.)
        if writer.has_ansi_escapes() {
            return self.stock.format_event(ctx, writer, event);
        }
        timestamp(&mut writer)?;
        writer.write_str(level(event.metadata().level()))?;
        if let Some(scope) = ctx.event_scope() {
            let mut seen = false;
            for span in scope.from_root() {
                writer.write_str(span.metadata().name())?;
                let extensions = span.extensions();
                if let Some(fields) = extensions.get::<FormattedFields<N>>()
                    && !fields.is_empty()
                {
                    writer.write_char('{')?;
                    writer.write_str(&fields.fields)?;
                    writer.write_char('}')?;
                }
                writer.write_char(':')?;
                seen = true;
            }
            if seen {
                writer.write_char(' ')?;
            }
        }
        ctx.format_fields(writer.by_ref(), event)?;
        writer.write_char('\n')
    }
}

/// The level as tracing-subscriber pads it, and the space after it.
fn level(level: &tracing::Level) -> &'static str {
    match *level {
        tracing::Level::TRACE => "TRACE ",
        tracing::Level::DEBUG => "DEBUG ",
        tracing::Level::INFO => " INFO ",
        tracing::Level::WARN => " WARN ",
        tracing::Level::ERROR => "ERROR ",
    }
}

/// The first second of the year 10000: from there on (and before 1970) tracing-subscriber
/// writes the year its own way, and the time is left to it.
const YEAR_10000: u64 = 253_402_300_800;

/// The time now as tracing-subscriber's `SystemTime` writes it, and a space.
fn timestamp(writer: &mut Writer<'_>) -> fmt::Result {
    match std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH) {
        Ok(since) if since.as_secs() < YEAR_10000 => {
            let mut text = [0; 28];
            write_utc(since.as_secs(), since.subsec_micros(), &mut text);
            // Only ASCII digits and punctuation went in.
            writer.write_str(std::str::from_utf8(&text).map_err(|_| fmt::Error)?)
        }
        _ => {
            // As tracing-subscriber's formatter does when its timer fails.
            if SystemTime.format_time(writer).is_err() {
                writer.write_str("<unknown time>")?;
            }
            writer.write_char(' ')
        }
    }
}

/// `YYYY-MM-DDTHH:MM:SS.ffffffZ ` for `secs` seconds and `micros` microseconds past the Unix
/// epoch (UTC, no leap seconds, a year below 10000).
fn write_utc(secs: u64, micros: u32, out: &mut [u8; 28]) {
    let (year, month, day) = civil_from_days(secs / 86_400);
    let in_day = secs % 86_400;
    let (hour, minute, second) = (in_day / 3600, in_day / 60 % 60, in_day % 60);
    // Each field's digits and the character after them.
    let fields = [
        (0..4, year, b'-'),
        (5..7, month, b'-'),
        (8..10, day, b'T'),
        (11..13, hour, b':'),
        (14..16, minute, b':'),
        (17..19, second, b'.'),
        (20..26, u64::from(micros), b'Z'),
    ];
    for (at, value, after) in fields {
        let end = at.end;
        digits(&mut out[at], value);
        out[end] = after;
    }
    out[27] = b' ';
}

/// `value`'s last `out.len()` decimal digits, zero-padded.
fn digits(out: &mut [u8], mut value: u64) {
    for d in out.iter_mut().rev() {
        // A digit: below 10.
        *d = b'0' + u8::try_from(value % 10).unwrap_or(0);
        value /= 10;
    }
}

/// The proleptic Gregorian (year, month, day) of `days` days past 1970-01-01: Howard
/// Hinnant's `civil_from_days`, for days from the epoch on.
fn civil_from_days(days: u64) -> (u64, u64, u64) {
    // Counted from 0000-03-01, in 400-year eras of 146,097 days; a year from March on.
    let z = days + 719_468;
    let era = z / 146_097;
    let day_of_era = z % 146_097;
    let year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_from_march = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * month_from_march + 2) / 5 + 1;
    let month = if month_from_march < 10 {
        month_from_march + 3
    } else {
        month_from_march - 9
    };
    let year = year_of_era + era * 400 + u64::from(month <= 2);
    (year, month, day)
}

/// The fields of the text line (a span's, stored when it is made, and an event's): the text
/// of tracing-subscriber's `DefaultFields` without colour. With colour on, `DefaultFields`
/// writes them.
#[derive(Clone, Copy, Debug, Default)]
pub struct TextFields;

impl<'writer> FormatFields<'writer> for TextFields {
    fn format_fields<R: RecordFields>(&self, writer: Writer<'writer>, fields: R) -> fmt::Result {
        if writer.has_ansi_escapes() {
            return DefaultFields::new().format_fields(writer, fields);
        }
        let mut visitor = FieldsOf {
            sanitize: writer.sanitizes_ansi_escapes(),
            writer,
            first: true,
            result: Ok(()),
        };
        fields.record(&mut visitor);
        visitor.result
    }
}

/// `DefaultFields`'s visitor without colour: `name=value` pairs, `value` as `Debug` writes it,
/// apart by one space; the message first, its text alone and its control characters escaped
/// (when the subscriber sanitises, as it does by default).
struct FieldsOf<'a> {
    writer: Writer<'a>,
    sanitize: bool,
    /// No field written yet.
    first: bool,
    result: fmt::Result,
}

impl FieldsOf<'_> {
    /// Writes the separator and `name=` of a field that is not the message, unless the field
    /// is one tracing-log's metadata (`log.target` and the like), which is not written: returns
    /// whether to write the value.
    fn key(&mut self, name: &str) -> bool {
        if name.starts_with("log.") {
            return false;
        }
        self.pad();
        let name = name.strip_prefix("r#").unwrap_or(name);
        self.result = self
            .result
            .and_then(|()| self.writer.write_str(name))
            .and_then(|()| self.writer.write_char('='));
        true
    }

    fn pad(&mut self) {
        if self.first {
            self.first = false;
        } else {
            self.result = self.result.and_then(|()| self.writer.write_char(' '));
        }
    }

    fn message(&mut self, value: &dyn fmt::Debug) {
        self.pad();
        if self.result.is_err() {
            return;
        }
        self.result = if self.sanitize {
            write!(Escaping(&mut self.writer), "{value:?}")
        } else {
            write!(self.writer, "{value:?}")
        };
    }
}

impl Visit for FieldsOf<'_> {
    fn record_str(&mut self, field: &Field, value: &str) {
        if self.result.is_err() {
            return;
        }
        if field.name() == "message" {
            self.message(&format_args!("{value}"));
        } else if self.key(field.name()) {
            self.result = write!(self.writer, "{value:?}");
        }
    }

    fn record_u64(&mut self, field: &Field, value: u64) {
        if self.result.is_err() {
            return;
        }
        if field.name() == "message" {
            self.message(&value);
        } else if self.key(field.name()) {
            self.result = write!(self.writer, "{value}");
        }
    }

    fn record_error(&mut self, field: &Field, value: &(dyn std::error::Error + 'static)) {
        let sanitize = self.sanitize;
        match value.source() {
            Some(source) => self.record_debug(
                field,
                &format_args!(
                    "{} {}.sources={}",
                    Escaped(value, sanitize),
                    field.name(),
                    Sources(source, sanitize)
                ),
            ),
            None => self.record_debug(field, &format_args!("{}", Escaped(value, sanitize))),
        }
    }

    fn record_debug(&mut self, field: &Field, value: &dyn fmt::Debug) {
        if self.result.is_err() {
            return;
        }
        if field.name() == "message" {
            self.message(value);
        } else if self.key(field.name()) {
            self.result = write!(self.writer, "{value:?}");
        }
    }
}

/// Writes through to the line with terminal control characters escaped, as
/// tracing-subscriber's sanitising writer does: ESC, BEL, BS, FF and DEL as `\x1b` and the
/// like, the C1 controls (U+0080 to U+009F) as `\u{80}` and the like.
struct Escaping<'a, W: fmt::Write>(&'a mut W);

impl<W: fmt::Write> fmt::Write for Escaping<'_, W> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        // The C1 controls are 0xC2 0x80..=0x9F in UTF-8: a text without 0xC2 and the five
        // bytes has none of them.
        if !s
            .bytes()
            .any(|b| matches!(b, 0x1b | 0x07 | 0x08 | 0x0c | 0x7f | 0xc2))
        {
            return self.0.write_str(s);
        }
        for ch in s.chars() {
            match ch {
                '\x1b' => self.0.write_str("\\x1b")?,
                '\x07' => self.0.write_str("\\x07")?,
                '\x08' => self.0.write_str("\\x08")?,
                '\x0c' => self.0.write_str("\\x0c")?,
                '\x7f' => self.0.write_str("\\x7f")?,
                '\u{80}'..='\u{9f}' => write!(self.0, "\\u{{{:x}}}", u32::from(ch))?,
                _ => self.0.write_char(ch)?,
            }
        }
        Ok(())
    }
}

/// A value's `Display`, escaped as [`Escaping`] does when `.1` holds; `Debug` writes the same.
struct Escaped<T>(T, bool);

impl<T: fmt::Display> fmt::Display for Escaped<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.1 {
            write!(Escaping(f), "{}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

impl<T: fmt::Display> fmt::Debug for Escaped<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

/// An error and its sources as a list, `[first, second]`, each escaped.
struct Sources<'a>(&'a (dyn std::error::Error + 'static), bool);

impl fmt::Display for Sources<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut list = f.debug_list();
        let mut next = Some(self.0);
        while let Some(error) = next {
            list.entry(&Escaped(error, self.1));
            next = error.source();
        }
        list.finish()
    }
}

#[cfg(test)]
mod tests {
    use std::sync::{Arc, Mutex};

    use super::*;

    /// Whether the Gregorian year `y` has a 29 February.
    fn leap(y: u64) -> bool {
        (y.is_multiple_of(4) && !y.is_multiple_of(100)) || y.is_multiple_of(400)
    }

    /// The (year, month, day) of `days` past 1970-01-01, counted out a year and a month at
    /// a time.
    fn counted(mut days: u64) -> (u64, u64, u64) {
        let mut year = 1970;
        loop {
            let length = if leap(year) { 366 } else { 365 };
            if days < length {
                break;
            }
            days -= length;
            year += 1;
        }
        let lengths = [
            31,
            if leap(year) { 29 } else { 28 },
            31,
            30,
            31,
            30,
            31,
            31,
            30,
            31,
            30,
            31,
        ];
        let mut month = 1;
        for length in lengths {
            if days < length {
                break;
            }
            days -= length;
            month += 1;
        }
        (year, month, days + 1)
    }

    #[test]
    fn every_day_from_1970_to_9999_is_the_counted_day() {
        let last = YEAR_10000 / 86_400;
        let mut want = (1970, 1, 1);
        for days in 0..last {
            assert_eq!(civil_from_days(days), want, "day {days}");
            // The next day, by hand.
            let (y, m, d) = want;
            let length = match m {
                2 if leap(y) => 29,
                2 => 28,
                4 | 6 | 9 | 11 => 30,
                _ => 31,
            };
            want = match (m, d == length) {
                (12, true) => (y + 1, 1, 1),
                (_, true) => (y, m + 1, 1),
                _ => (y, m, d + 1),
            };
        }
        assert_eq!(want, (10_000, 1, 1));
        // The day-by-day walk itself against the count from the epoch, at some days.
        for days in [0, 59, 365, 10_956, 11_016, 20_444, 47_541, 2_932_896] {
            assert_eq!(civil_from_days(days), counted(days), "day {days}");
        }
    }

    #[test]
    fn a_time_is_written_as_tracing_subscriber_writes_it() {
        let text = |secs, micros| {
            let mut out = [0; 28];
            write_utc(secs, micros, &mut out);
            String::from_utf8(out.to_vec()).unwrap()
        };
        // tracing-subscriber's own cases for its `DateTime` from the epoch on
        // (src/fmt/time/datetime.rs, 0.3.23), and the ends of this range.
        assert_eq!(text(0, 0), "1970-01-01T00:00:00.000000Z ");
        assert_eq!(text(0, 1), "1970-01-01T00:00:00.000001Z ");
        assert_eq!(text(0, 500_000), "1970-01-01T00:00:00.500000Z ");
        assert_eq!(text(1, 1), "1970-01-01T00:00:01.000001Z ");
        assert_eq!(text(61, 1), "1970-01-01T00:01:01.000001Z ");
        assert_eq!(text(3661, 1), "1970-01-01T01:01:01.000001Z ");
        assert_eq!(text(86_400 + 3661, 1), "1970-01-02T01:01:01.000001Z ");
        assert_eq!(text(2_147_483_647, 0), "2038-01-19T03:14:07.000000Z ");
        assert_eq!(text(2_147_483_648, 0), "2038-01-19T03:14:08.000000Z ");
        assert_eq!(text(11_847_456_541, 0), "2345-06-07T08:09:01.000000Z ");
        assert_eq!(text(951_782_400, 7), "2000-02-29T00:00:00.000007Z ");
        assert_eq!(
            text(YEAR_10000 - 1, 999_999),
            "9999-12-31T23:59:59.999999Z "
        );
    }

    /// A writer that keeps what it is given.
    #[derive(Clone, Default)]
    struct Captured(Arc<Mutex<Vec<u8>>>);

    impl std::io::Write for Captured {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    impl<'a> tracing_subscriber::fmt::MakeWriter<'a> for Captured {
        type Writer = Self;
        fn make_writer(&'a self) -> Self {
            self.clone()
        }
    }

    #[derive(Debug)]
    struct Failed(&'static str, Option<Box<Failed>>);

    impl fmt::Display for Failed {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(self.0)
        }
    }

    impl std::error::Error for Failed {
        fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
            self.1.as_deref().map(|e| e as _)
        }
    }

    /// Events of every kind (the access log's own among them), inside and outside spans.
    fn events() {
        tracing::info!(plain = 1u64, "outside any span");
        let span = tracing::info_span!(
            "request",
            method = %"POST",
            uri = %"/gait?x=\"quoted\"",
            request_id = "id \"7\"\n",
        );
        let _entered = span.enter();
        tracing::info!(target: "tower_http::trace::on_response", latency = %"12 μs", status = 200u64, "finished processing request");
        tracing::warn!(
            nan = f64::NAN,
            negative = -3i64,
            big = u128::MAX,
            flag = false,
            bytes = tracing::field::display("ab"),
            debug = ?Some("x"),
            r#type = "raw name",
            "a \"quoted\" message\twith \x1b[31m, \u{85}, \u{7f}, \u{9f}, \u{a0}, \u{c2}"
        );
        let error = Failed(
            "top",
            Some(Box::new(Failed(
                "middle \x1b",
                Some(Box::new(Failed("root", None))),
            ))),
        );
        tracing::error!(
            error = &error as &(dyn std::error::Error + 'static),
            "failed"
        );
        tracing::error!(error = &Failed("alone \x07", None) as &(dyn std::error::Error + 'static));
        let message = "a message given as a str field \x08";
        tracing::info!(message, other = "x");
        tracing::info!(status = 7u64);
        // A C1 control alone (no other character to escape in the text); a name given as
        // `r#…` in a string (the macros strip a raw identifier's `r#` themselves).
        tracing::info!("only a C1 control: \u{9b}[31m");
        tracing::info!("r#kind" = "spelt raw", "r#" = 1u64);
        tracing::debug!(message = 42u64, "log.target" = "hidden", after = 1u64);
        let empty = tracing::info_span!("bare");
        let _inner = empty.enter();
        tracing::trace!("in a span without fields");
        let inner = tracing::info_span!("inner", depth = 2u64);
        let _deeper = inner.enter();
        inner.record("depth", 3u64);
        tracing::info!(parent: &span, "with an explicit parent");
        tracing::info!("three spans deep");
        tracing::error!("");
    }

    /// tracing-subscriber's text subscriber as the service configures it (every level), into
    /// `theirs`, and the same with our formatter, into `ours`.
    fn subscribers(
        ansi: bool,
        sanitize: bool,
        theirs: &Captured,
        ours: &Captured,
    ) -> (
        impl tracing::Subscriber + Send + Sync,
        impl tracing::Subscriber + Send + Sync,
    ) {
        let builder = || {
            tracing_subscriber::fmt()
                .with_max_level(tracing::Level::TRACE)
                .with_target(false)
                .with_ansi(ansi)
                .with_ansi_sanitization(sanitize)
        };
        (
            builder().with_writer(theirs.clone()).finish(),
            builder()
                .with_writer(ours.clone())
                .fmt_fields(TextFields)
                .event_format(TextLine::new())
                .finish(),
        )
    }

    fn lines(subscriber: impl tracing::Subscriber + Send + Sync, out: &Captured) -> String {
        tracing::subscriber::with_default(subscriber, events);
        String::from_utf8(out.0.lock().unwrap().clone()).unwrap()
    }

    #[test]
    fn the_text_line_is_tracing_subscribers_text_line_byte_for_byte() {
        let (theirs, ours) = (Captured::default(), Captured::default());
        for sanitize in [true, false] {
            let (them, us) = subscribers(false, sanitize, &theirs, &ours);
            let (want, got) = (lines(them, &theirs), lines(us, &ours));
            theirs.0.lock().unwrap().clear();
            ours.0.lock().unwrap().clear();
            assert_eq!(want.lines().count(), 14, "{want}");
            assert_eq!(got.lines().count(), 14, "{got}");
            for (w, g) in want.lines().zip(got.lines()) {
                // The times differ (a few microseconds apart); their form is the same.
                let (w_time, w_rest) = w.split_at(27);
                let (g_time, g_rest) = g.split_at(27);
                assert_eq!(g_rest, w_rest, "sanitize {sanitize}");
                assert_eq!(g_time.len(), w_time.len());
                assert!(
                    g_time
                        .bytes()
                        .zip(w_time.bytes())
                        .all(|(a, b)| a.is_ascii_digit() == b.is_ascii_digit()
                            && (a.is_ascii_digit() || a == b)),
                    "{g_time} against {w_time}"
                );
                // Ours were written after theirs.
                assert!(g_time >= w_time, "{g_time} before {w_time}");
            }
            assert!(got.ends_with('\n'));
        }
    }

    #[test]
    fn with_colour_on_the_line_is_tracing_subscribers_own() {
        let (theirs, ours) = (Captured::default(), Captured::default());
        let (them, us) = subscribers(true, true, &theirs, &ours);
        let (want, got) = (lines(them, &theirs), lines(us, &ours));
        assert!(want.contains('\u{1b}'));
        let strip = |s: &str| -> Vec<String> {
            s.lines()
                .map(|l| l.split_once(' ').map_or("", |(_, rest)| rest).to_owned())
                .collect()
        };
        assert_eq!(strip(&got), strip(&want));
    }
}

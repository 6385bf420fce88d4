//! A first, iterative pass over the XML before urdf-rs sees it: urdf-rs (and
//! serde under it) recurse once per nesting level, so a deeply nested
//! document would overflow the stack there; and it keeps the first root
//! element and drops whatever follows. quick-xml's reader keeps no stack of
//! its own beyond the open names, so this pass is safe at any depth.

use crate::MAX_DEPTH;
use crate::error::{UrdfErrorKind as K, position};
use quick_xml::events::Event;

/// Refuses what is not well-formed XML, elements nested deeper than
/// [`MAX_DEPTH`], and a second root element; text, comments and processing
/// instructions after the root pass.
pub(crate) fn scan(text: &str) -> Result<(), K> {
    let mut reader = quick_xml::Reader::from_str(text);
    let mut depth = 0usize;
    // the root's name, and whether it has closed
    let mut root: Option<(String, bool)> = None;
    loop {
        let at = usize::try_from(reader.buffer_position()).unwrap_or(usize::MAX);
        let (start, empty) = match reader.read_event() {
            Ok(Event::Eof) => return Ok(()),
            Ok(Event::Start(e)) => (e, false),
            Ok(Event::Empty(e)) => (e, true),
            Ok(Event::End(_)) => {
                depth = depth.saturating_sub(1);
                if depth == 0
                    && let Some((_, closed)) = &mut root
                {
                    *closed = true;
                }
                continue;
            }
            Ok(_) => continue,
            Err(e) => {
                let at = usize::try_from(reader.error_position()).unwrap_or(usize::MAX);
                let (line, column) = position(text, at);
                return Err(K::Parse {
                    message: e.to_string(),
                    line: Some(line),
                    column: Some(column),
                });
            }
        };
        let name = || String::from_utf8_lossy(start.name().as_ref()).into_owned();
        if depth == 0 {
            match &root {
                Some((first, true)) => {
                    let (line, column) = position(text, at);
                    return Err(K::SecondRoot {
                        root: first.clone(),
                        element: name(),
                        line,
                        column,
                    });
                }
                Some((_, false)) => {}
                None => root = Some((name(), empty)),
            }
        }
        if depth >= MAX_DEPTH {
            let (line, column) = position(text, at);
            return Err(K::TooDeep {
                max: MAX_DEPTH,
                line,
                column,
            });
        }
        if !empty {
            depth += 1;
        }
    }
}

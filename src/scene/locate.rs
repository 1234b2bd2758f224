//! Finds the line of a field in a scene file's text, so that an error found
//! after parsing (a negative pitch, say) can still name the line.
//!
//! serde keeps no spans, so the text is scanned for `name:` keys outside
//! comments and strings, each key of the dotted path searched after the
//! previous one.

/// 1-based line of the field `dotted` (e.g. `"path.pitch"`) in `source`,
/// or of the deepest parent found.
pub fn locate_field(source: &str, dotted: &str) -> Option<usize> {
    let keys = keys(source);
    let mut from = 0;
    let mut line = None;
    for part in dotted.split('.') {
        match keys.iter().skip(from).position(|(k, _)| k == part) {
            Some(i) => {
                line = Some(keys[from + i].1);
                from += i + 1;
            }
            None => break,
        }
    }
    line
}

/// Whether the field `dotted` (e.g. `"head.speed"`) is written in `source`.
pub fn has_field(source: &str, dotted: &str) -> bool {
    let keys = keys(source);
    let mut from = 0;
    for part in dotted.split('.') {
        match keys.iter().skip(from).position(|(k, _)| k == part) {
            Some(i) => from += i + 1,
            None => return false,
        }
    }
    true
}

/// Every `identifier :` key with its 1-based line, in order.
fn keys(source: &str) -> Vec<(String, usize)> {
    let chars: Vec<char> = source.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    while i < chars.len() {
        let c = chars[i];
        if c == '\n' {
            line += 1;
            i += 1;
        } else if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && chars.get(i + 1) == Some(&'*') {
            i += 2;
            while i + 1 < chars.len() && !(chars[i] == '*' && chars[i + 1] == '/') {
                if chars[i] == '\n' {
                    line += 1;
                }
                i += 1;
            }
            i += 2;
        } else if c == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    i += 1;
                } else if chars[i] == '\n' {
                    line += 1;
                }
                i += 1;
            }
            i += 1;
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let mut j = i;
            while j < chars.len() && (chars[j] == ' ' || chars[j] == '\t') {
                j += 1;
            }
            if chars.get(j) == Some(&':') && chars.get(j + 1) != Some(&':') {
                out.push((chars[start..i].iter().collect(), line));
            }
        } else {
            i += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_fields_are_found_after_their_parent() {
        let src = "Scene(\n  // pitch: 1 in a comment\n  dragon: Standard(width: 0.3),\n  path: Spiral(\n    pitch: -1.0,\n  ),\n)";
        assert_eq!(locate_field(src, "path.pitch"), Some(5));
        assert_eq!(locate_field(src, "dragon.width"), Some(3));
        assert_eq!(locate_field(src, "path.nothing"), Some(4));
    }
}

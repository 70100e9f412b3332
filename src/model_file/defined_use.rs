//! Where a problem with a `#define`d name lies in the user's GLSL. naga's GLSL front end gives
//! the tokens a macro expands to the place of the macro's definition: a `.brdf` file's
//! parameters are `#define`s in the generated text before the user's ([`super::brdf_param`]),
//! so an expression that uses one (`2.0 * bright`) spans from that generated text into the
//! user's, and naga names no place of the use itself. The nearest honest place is the use of a
//! defined name nearest to where that span ends in the user's text: this module finds it.

/// The names `prefix` defines with `#define NAME ...` lines, in order.
#[must_use]
pub fn defined_names(prefix: &str) -> Vec<&str> {
    prefix
        .lines()
        .filter_map(|line| line.trim_start().strip_prefix("#define"))
        .filter_map(|rest| rest.split_whitespace().next())
        .collect()
}

/// The use of one of `names` in `source` nearest to byte `at` (a whole identifier outside a
/// `//` comment), as its byte offset and the name; None where `source` uses none of them.
#[must_use]
pub fn nearest_use<'a>(source: &str, names: &[&'a str], at: usize) -> Option<(usize, &'a str)> {
    let identifier = |c: char| c.is_ascii_alphanumeric() || c == '_';
    names
        .iter()
        .flat_map(|name| {
            source
                .match_indices(name)
                .map(move |(offset, _)| (offset, *name))
        })
        .filter(|(offset, name)| {
            let before = source[..*offset].chars().next_back();
            let after = source[offset + name.len()..].chars().next();
            let line_start = source[..*offset].rfind('\n').map_or(0, |i| i + 1);
            !before.is_some_and(identifier)
                && !after.is_some_and(identifier)
                && !source[line_start..*offset].contains("//")
        })
        .min_by_key(|(offset, name)| {
            if at < *offset {
                offset - at
            } else {
                at.saturating_sub(offset + name.len())
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defined_names_are_read_off_the_define_lines() {
        let prefix = "#version 450\nfloat g;\n#define flag (g != 0.0)\n  #define tint c\n";
        assert_eq!(defined_names(prefix), vec!["flag", "tint"]);
    }

    #[test]
    fn the_nearest_whole_use_outside_a_comment_is_found_on_either_side() {
        let source =
            "// flag here is a comment\nfloat a = 2.0 * flag;\nfloat b = flagged + flag;\n";
        let first = source.find("* flag").map(|i| i + 2);
        // From the end of `2.0`, the use after it; from the end of `flagged +`, the one after.
        let two = source.find("2.0").map(|i| i + 3);
        assert_eq!(
            two.and_then(|at| nearest_use(source, &["flag"], at)),
            first.map(|i| (i, "flag"))
        );
        let plus = source.find("+ flag").map(|i| i + 2);
        assert_eq!(
            plus.and_then(|at| nearest_use(source, &["flag"], at - 1)),
            plus.map(|i| (i, "flag"))
        );
        // A use before the point: `flag * 2.0` ends after it.
        let before = "float a = flag * 2.0;";
        assert_eq!(
            nearest_use(before, &["flag"], before.len() - 1),
            Some((10, "flag"))
        );
        assert_eq!(nearest_use("float flagged;", &["flag"], 0), None);
    }
}

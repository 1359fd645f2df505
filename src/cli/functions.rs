//! `gimbal functions`: every function and operator of the expression language, each with
//! its signature and one line in the reader's language, read from the function table
//! (`expr::functions::FUNCTIONS`), so the list is never out of date.

use super::output::say;
use std::process::ExitCode;

use crate::expr::functions::FUNCTIONS;
use crate::text::Lang;
use crate::text::cli as t;

/// The list as text in `lang`.
pub fn list(lang: Lang) -> String {
    let mut s = format!("{}\n", t::FUNCTIONS_HEADING.get(lang));
    for f in FUNCTIONS {
        let aliases = if f.aliases.is_empty() {
            String::new()
        } else {
            format!(" [{}]", f.aliases.join(", "))
        };
        s.push_str(&format!(
            "  {}{aliases}\n      {}\n",
            f.signature(),
            f.doc.get(lang)
        ));
    }
    s.push_str(&format!("\n{}\n", t::OPERATORS_HEADING.get(lang)));
    for op in [
        t::OP_COMPARE,
        t::OP_ADD,
        t::OP_MUL,
        t::OP_NEG,
        t::OP_POW,
        t::OP_PART,
        t::OP_BRACKETS,
    ] {
        s.push_str(&format!("  {}\n", op.get(lang)));
    }
    s.push_str(&format!(
        "\n{}\n{}\n",
        t::CONSTANTS_LINE.get(lang),
        t::RESERVED_LINE.get(lang)
    ));
    s
}

pub fn run(lang: Lang) -> ExitCode {
    say(list(lang).trim_end());
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_is_listed_with_its_signature_in_both_languages() {
        for lang in Lang::ALL {
            let s = list(lang);
            for f in FUNCTIONS {
                assert!(s.contains(&f.signature()), "{}", f.name);
                assert!(s.contains(f.doc.get(lang)), "{}", f.name);
            }
            assert!(s.contains("a ^ b"), "{s}");
        }
        assert!(list(Lang::Ko).contains("연산자"));
        assert!(
            list(Lang::En).contains("  rot_z(scalar) [Rz, R_z]\n"),
            "{}",
            list(Lang::En)
        );
    }
}

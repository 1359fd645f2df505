//! Names: params, vars and defs well formed, and every formula reading only names and functions that exist.

use std::collections::BTreeSet;

use super::*;
use crate::expr::env::{CONSTANTS, is_reserved};
use crate::expr::functions::{all_names, lookup};
use crate::expr::suggest::closest;
use crate::expr::{ExprKind, parse};
use crate::lesson::formula::Formula;
use crate::lesson::locate::Key;

impl Checker<'_> {
    pub(super) fn names(&mut self) {
        let l = self.lesson;
        // Where each name is written: a param's `name` value, a var's or def's key.
        let mut places: Vec<(&str, Vec<Key<'_>>, bool)> = Vec::new();
        for (i, p) in l.params.iter().enumerate() {
            places.push((
                p.name.as_str(),
                vec![Key::Name("params"), Key::Index(i), Key::Name("name")],
                false,
            ));
        }
        for name in l.vars.keys() {
            places.push((
                name.as_str(),
                vec![Key::Name("vars"), Key::Name(name)],
                true,
            ));
        }
        let mut seen = BTreeSet::new();
        for (i, p) in l.params.iter().enumerate() {
            if !seen.insert(p.name.as_str()) {
                self.path_error(
                    &places[i].1,
                    &format!("\"{}\"", p.name),
                    format!("param '{}' is defined twice", p.name),
                );
            }
        }
        for name in l.vars.keys() {
            if !seen.insert(name.as_str()) {
                self.key_error(
                    &[Key::Name("vars"), Key::Name(name)],
                    name,
                    format!("'{name}' is both a param and a var"),
                );
            }
        }
        for name in l.defs.keys() {
            places.push((
                name.as_str(),
                vec![Key::Name("defs"), Key::Name(name)],
                true,
            ));
        }
        for (name, path, is_key) in places {
            let valid =
                parse(name).is_ok_and(|e| matches!(e.kind, ExprKind::Var(ref n) if n == name));
            let message = if !valid {
                format!("'{name}' is not a valid name (letters, digits, '_')")
            } else if lookup(name).is_some() || is_reserved(name) {
                format!(
                    "'{name}' is already a function or constant of the expression language (`gimbal functions` lists them); choose another name"
                )
            } else {
                continue;
            };
            if is_key {
                self.key_error(&path, name, message);
            } else {
                self.path_error(&path, name, message);
            }
        }
        for name in l.defs.keys() {
            if seen.contains(name.as_str()) {
                self.key_error(
                    &[Key::Name("defs"), Key::Name(name)],
                    name,
                    format!("'{name}' is both a def and a param or var"),
                );
            }
        }
    }

    /// Names a formula reads must be params, vars (when allowed), defs or constants.
    pub(super) fn known_names(&mut self, f: &Formula, what: &str, vars_allowed: bool) -> bool {
        let Ok(e) = &f.parsed else {
            if let Err(err) = &f.parsed {
                let offset = f.file_offset(err.span.start);
                self.error_at(
                    offset,
                    format!("{what} does not parse: {}", err.message.en()),
                );
            }
            return false;
        };
        let mut unknown = None;
        e.walk(&mut |node| {
            if let ExprKind::Call {
                name, name_span, ..
            } = &node.kind
                && unknown.is_none()
                && lookup(name).is_none()
            {
                unknown = Some((name.clone(), *name_span));
            }
        });
        if let Some((name, span)) = unknown {
            let hint = closest(&name, all_names())
                .map(|c| format!(" — did you mean {c}?"))
                .unwrap_or_default();
            self.error_at(
                f.file_offset(span.start),
                format!("{what}: unknown function '{name}'{hint}"),
            );
            return false;
        }
        let l = self.lesson;
        for (name, _) in e.variables() {
            let is_param = l.params.iter().any(|p| p.name == name);
            let is_var = l.vars.contains_key(&name);
            if is_param
                || self.given.contains(&name)
                || self.defs.contains(&name)
                || CONSTANTS.contains(&name.as_str())
                || (vars_allowed && is_var)
            {
                continue;
            }
            let why = if is_var {
                " (a var is sampled for claims and formulas; live panels use params)"
            } else {
                ""
            };
            self.formula_error(
                f,
                what,
                format!(
                    "'{name}' is not a param{} or def of this lesson{why}",
                    if vars_allowed { ", var" } else { "" }
                ),
            );
            return false;
        }
        true
    }
}

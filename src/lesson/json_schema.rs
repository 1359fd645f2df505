//! The JSON Schema of the lesson format, generated from the schema types, so editors can
//! complete and validate lesson keys (with a TOML language server such as taplo).
//! The repository keeps a copy in `lesson.schema.json`; a test keeps it current.
//!
//! What the derive gives is reshaped for editors:
//! - an optional key is its type, not `anyOf: [X, null]` (TOML has no null, and a validator
//!   facing `anyOf` names no key: "not valid under any of the schemas listed"), and has no
//!   `"default": null` (taplo's completion turns a default into TOML and crashes on null,
//!   tamasfe/taplo#298, inside `[steps.exercise]` where most keys are optional);
//! - a text by language takes only `en` and `ko` (one schema of two types, so that `kr`
//!   is named as the bad key);
//! - a model is one of [`MODEL_NAMES`].
//!
//! What compares fields (a value outside `min..max`) stays `gimbal check`'s.

use serde_json::{Value, json};

use super::model::MODEL_NAMES;
use super::schema::Lesson;

/// The schema as pretty-printed JSON.
pub fn lesson_schema() -> String {
    let schema = schemars::schema_for!(Lesson);
    let mut v = serde_json::to_value(&schema).unwrap_or_default();
    reshape(&mut v);
    if let Some(defs) = v.get_mut("$defs").and_then(Value::as_object_mut) {
        if let Some(text) = defs.get_mut("Text") {
            // One schema of two types, not `anyOf`: a validator then names the bad key.
            *text = json!({
                "description": "Prose: a plain string (English), or a table by language with en (required) and ko.",
                "type": ["string", "object"],
                "properties": {
                    "en": { "type": "string", "description": "The English text." },
                    "ko": { "type": "string", "description": "The Korean text: the same $…$ formulas and {templates} as the English." }
                },
                "additionalProperties": false
            });
        }
        for table in ["Wireframe", "Explorer"] {
            if let Some(model) = defs
                .get_mut(table)
                .and_then(|t| t.get_mut("properties"))
                .and_then(|p| p.get_mut("model"))
                .and_then(Value::as_object_mut)
            {
                model.insert("enum".into(), json!(MODEL_NAMES));
            }
        }
    }
    serde_json::to_string_pretty(&v).unwrap_or_else(|_| "{}".into()) + "\n"
}

/// Optional keys as their own type, without nulls (see the module's note).
fn reshape(v: &mut Value) {
    match v {
        Value::Object(o) => {
            if o.get("default") == Some(&Value::Null) {
                o.remove("default");
            }
            if let Some(Value::Array(types)) = o.get_mut("type") {
                types.retain(|t| t != "null");
                if types.len() == 1 {
                    let t = types[0].clone();
                    o.insert("type".into(), t);
                }
            }
            if let Some(Value::Array(any)) = o.get("anyOf") {
                let not_null: Vec<Value> = any
                    .iter()
                    .filter(|s| s.get("type") != Some(&json!("null")))
                    .cloned()
                    .collect();
                if not_null.len() == 1 && any.len() == 2 {
                    o.remove("anyOf");
                    if let Value::Object(inner) = &not_null[0] {
                        for (k, x) in inner {
                            o.entry(k.clone()).or_insert_with(|| x.clone());
                        }
                    }
                }
            }
            for x in o.values_mut() {
                reshape(x);
            }
        }
        Value::Array(a) => a.iter_mut().for_each(reshape),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::Map;

    fn schema() -> Value {
        serde_json::from_str(&lesson_schema()).unwrap()
    }

    fn walk(v: &Value, f: &mut impl FnMut(&Map<String, Value>)) {
        match v {
            Value::Object(o) => {
                f(o);
                o.values().for_each(|x| walk(x, f));
            }
            Value::Array(a) => a.iter().for_each(|x| walk(x, f)),
            _ => {}
        }
    }

    #[test]
    fn no_optional_key_is_a_union_with_null_nor_defaults_to_null() {
        let s = schema();
        walk(&s, &mut |o| {
            assert_ne!(o.get("default"), Some(&Value::Null), "{o:?}");
            assert_ne!(o.get("type"), Some(&json!("null")), "{o:?}");
            if let Some(Value::Array(t)) = o.get("type") {
                assert!(!t.contains(&json!("null")), "{o:?}");
            }
        });
        let ex = &s["$defs"]["Step"]["properties"]["exercise"];
        assert_eq!(ex["$ref"], "#/$defs/Exercise", "{ex}");
    }

    #[test]
    fn texts_take_en_and_ko_and_models_are_listed() {
        let s = schema();
        let by = &s["$defs"]["Text"];
        assert_eq!(by["additionalProperties"], false);
        assert!(by["properties"]["ko"].is_object());
        assert_eq!(
            s["$defs"]["Wireframe"]["properties"]["model"]["enum"],
            json!(MODEL_NAMES)
        );
    }
}

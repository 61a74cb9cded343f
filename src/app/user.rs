//! The window's user-defined techniques: which technique a control refers to ([`TechniqueId`]),
//! and each user technique's editor text beside the last version that compiled
//! ([`UserEntry`]). Plain data, saved with the session; no drawing here.

use serde::{Deserialize, Serialize};
use std::sync::Arc;
use terminator_core::expr::{ParamDecl, UserTechnique, check_params};
use terminator_core::{Technique, TechniqueRef, UserRef};

/// A technique as the window's controls name it: a built-in, or a user technique by the
/// number it was given when created (numbers are never reused, so deleting one leaves the
/// others' references intact).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TechniqueId {
    /// A shipped technique (saved as its id, e.g. "chiang").
    Builtin(Technique),
    /// A user technique (saved as `{"user": n}`).
    User {
        /// Its number.
        user: u32,
    },
}

impl From<Technique> for TechniqueId {
    fn from(t: Technique) -> Self {
        TechniqueId::Builtin(t)
    }
}

impl TechniqueId {
    /// A short unique key for texture and widget ids: "chiang", "user-3".
    pub fn key(self) -> String {
        match self {
            TechniqueId::Builtin(t) => t.id().to_owned(),
            TechniqueId::User { user } => format!("user-{user}"),
        }
    }

    /// The built-in, if it is one.
    pub fn builtin(self) -> Option<Technique> {
        match self {
            TechniqueId::Builtin(t) => Some(t),
            TechniqueId::User { .. } => None,
        }
    }
}

/// What the editor holds: a technique file's fields.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UserSource {
    /// Its name.
    pub name: String,
    /// A line saying what it is.
    pub description: String,
    /// The expression.
    pub expr: String,
    /// Declared parameters, each with a slider.
    pub params: Vec<ParamDecl>,
}

impl Default for UserSource {
    fn default() -> Self {
        Self {
            name: "mine".to_owned(),
            description: String::new(),
            // The talk's Eq. 3, a working start that shows every variable kind.
            expr: "smoothstep(0, sin(alpha + delta * (1 - ng_ns)), ng_wi)".to_owned(),
            params: Vec::new(),
        }
    }
}

impl UserSource {
    /// The source of a compiled technique.
    pub fn of(t: &UserTechnique) -> Self {
        Self {
            name: t.name.clone(),
            description: t.description.clone(),
            expr: t.expr.clone(),
            params: t.params.clone(),
        }
    }

    /// Compiles the source: the name, the declared parameters and the expression are checked;
    /// `Err` is one line, naming the position in the expression where there is one.
    pub fn compile(&self) -> Result<UserTechnique, String> {
        let name = self.name.trim();
        if name.is_empty() {
            return Err("name: give the technique a name".to_owned());
        }
        terminator_core::text::check_name(name).map_err(|e| e.to_string())?;
        if let Some(builtin) = terminator_core::given::builtin_named(name) {
            return Err(format!(
                "name: '{name}' is the built-in {builtin}'s; give your technique a name of its own"
            ));
        }
        terminator_core::text::check_description(&self.description).map_err(|e| e.to_string())?;
        check_params(&self.params).map_err(|e| e.to_string())?;
        UserTechnique::new(name, &self.expr, self.params.clone(), &self.description)
            .map_err(|e| format!("expression {e}"))
    }
}

/// One user technique in the window.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UserEntry {
    /// Its number (see [`TechniqueId::User`]).
    pub id: u32,
    /// What the editor shows, compiled or not.
    pub draft: UserSource,
    /// The last version that compiled: what every heatmap, sphere and export shows.
    pub good: UserSource,
    /// The declared parameters' values, in declaration order.
    pub values: Vec<f32>,
    /// `good`, compiled (rebuilt from it on load).
    #[serde(skip)]
    pub compiled: Option<Arc<UserTechnique>>,
    /// Why `draft` does not compile, if it does not.
    #[serde(skip)]
    pub error: Option<String>,
}

impl Default for UserEntry {
    fn default() -> Self {
        Self::new(0, UserSource::default()).expect("the default source compiles")
    }
}

impl UserEntry {
    /// An entry from a source that compiles, at its parameters' defaults.
    pub fn new(id: u32, source: UserSource) -> Result<Self, String> {
        let t = source.compile()?;
        Ok(Self {
            id,
            values: t.defaults(),
            draft: source.clone(),
            good: source,
            compiled: Some(Arc::new(t)),
            error: None,
        })
    }

    /// Recompiles the draft after an edit: when it compiles it becomes the good version (values
    /// of parameters that keep their name are kept, new ones start at their default);
    /// otherwise the error is kept for the editor and the good version stays.
    pub fn edited(&mut self) {
        match self.draft.compile() {
            Ok(t) => {
                let old: Vec<(String, f32)> = self
                    .good
                    .params
                    .iter()
                    .map(|p| p.name.clone())
                    .zip(self.values.iter().copied())
                    .collect();
                self.values = t
                    .params
                    .iter()
                    .map(|p| {
                        old.iter()
                            .find(|(n, _)| *n == p.name)
                            .map_or(p.default, |(_, v)| v.clamp(p.min, p.max))
                    })
                    .collect();
                self.good = self.draft.clone();
                self.compiled = Some(Arc::new(t));
                self.error = None;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// Rebuilds what is not saved (the compiled good version and the draft's error) after
    /// loading. `false` when even the good version does not compile (hand-edited state).
    pub fn restore(&mut self) -> bool {
        let Ok(t) = self.good.compile() else {
            return false;
        };
        // Missing or non-finite values read the default; the rest are clamped into range.
        self.values = (0..t.params.len())
            .map(|k| t.value(k, &self.values))
            .collect();
        self.compiled = Some(Arc::new(t));
        self.error = self.draft.compile().err();
        true
    }

    /// The good version with its values, as the core takes it.
    pub fn technique(&self) -> Option<TechniqueRef> {
        let t = self.compiled.clone()?;
        Some(TechniqueRef::User(UserRef {
            technique: t,
            values: self.values.clone(),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_edit_keeps_the_last_good_version() {
        let mut e = UserEntry::default();
        let before = e.technique().unwrap();
        e.draft.expr = "smoothstep(0, sin(alpha), ng_wi".to_owned();
        e.edited();
        assert!(
            e.error.as_deref().unwrap().contains("column"),
            "{:?}",
            e.error
        );
        assert_eq!(e.technique().unwrap(), before);
        e.draft.expr = "max(ng_wi, 0) ^ k".to_owned();
        e.draft.params.push(ParamDecl {
            name: "k".into(),
            min: 0.5,
            max: 4.0,
            default: 2.0,
        });
        e.edited();
        assert_eq!(e.error, None);
        assert_eq!(e.values, vec![2.0]);
        assert_ne!(e.technique().unwrap(), before);
    }

    #[test]
    fn values_survive_edits_that_keep_the_parameter() {
        let mut e = UserEntry::new(
            3,
            UserSource {
                expr: "k * ng_wi".into(),
                params: vec![ParamDecl {
                    name: "k".into(),
                    min: 0.0,
                    max: 1.0,
                    default: 0.5,
                }],
                ..UserSource::default()
            },
        )
        .unwrap();
        e.values[0] = 0.8;
        e.draft.expr = "k * ng_wi * ng_wi".into();
        e.edited();
        assert_eq!(e.values, vec![0.8]);
        e.draft.params[0].name = String::new();
        e.edited();
        assert!(e.error.as_deref().unwrap().contains("parameter name"));
    }

    #[test]
    fn a_name_of_a_built_in_or_with_hidden_text_is_refused() {
        for (name, says) in [
            ("Chiang", "built-in chiang"),
            ("off", "built-in harsh"),
            ("a\u{202E}b", "invisible"),
        ] {
            let mut e = UserEntry::default();
            let before = e.technique().unwrap();
            e.draft.name = name.to_owned();
            e.edited();
            let error = e.error.clone().unwrap_or_default();
            assert!(error.contains(says), "{name:?}: {error}");
            assert_eq!(e.technique().unwrap(), before);
        }
    }

    #[test]
    fn ids_save_as_before_for_built_ins() {
        let id = TechniqueId::Builtin(Technique::Chiang);
        assert_eq!(serde_json::to_string(&id).unwrap(), "\"chiang\"");
        let u = TechniqueId::User { user: 4 };
        let text = serde_json::to_string(&u).unwrap();
        assert_eq!(serde_json::from_str::<TechniqueId>(&text).unwrap(), u);
    }
}

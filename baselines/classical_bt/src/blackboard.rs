//! The blackboard: typed entries shared by the nodes of a tree, one scope per tree and
//! SubTree instance. Ports bound with `{key}` are resolved to entries when the tree is
//! built, so reading and writing them in a tick is an index, not a lookup.

use std::any::{Any, TypeId};
use std::collections::HashMap;
use std::fmt;

use crate::error::BtErrorKind;
use crate::ports::ParseFn;

/// Index of an entry in a tree's blackboard.
pub(crate) type EntryId = usize;

struct Entry {
    key: String,
    value: Option<Box<dyn Any>>,
    value_type: &'static str,
    declared: Option<(TypeId, &'static str)>,
}

/// All entries of one tree, and which key means which entry in each scope.
#[derive(Default)]
pub struct Blackboard {
    entries: Vec<Entry>,
    scopes: Vec<HashMap<String, EntryId>>,
}

impl fmt::Debug for Blackboard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut map = f.debug_map();
        for e in &self.entries {
            map.entry(&e.key, &e.value_type);
        }
        map.finish()
    }
}

impl Blackboard {
    pub(crate) fn new_scope(&mut self) -> usize {
        self.scopes.push(HashMap::new());
        self.scopes.len() - 1
    }

    pub(crate) fn lookup(&self, scope: usize, key: &str) -> Option<EntryId> {
        self.scopes[scope].get(key).copied()
    }

    /// The entry for `key` in `scope`, created (empty, untyped) if needed.
    pub(crate) fn entry(&mut self, scope: usize, key: &str) -> EntryId {
        if let Some(id) = self.lookup(scope, key) {
            return id;
        }
        self.entries.push(Entry {
            key: key.to_owned(),
            value: None,
            value_type: "nothing",
            declared: None,
        });
        let id = self.entries.len() - 1;
        self.scopes[scope].insert(key.to_owned(), id);
        id
    }

    /// Makes `key` in `scope` refer to an existing entry (SubTree remapping).
    pub(crate) fn alias(&mut self, scope: usize, key: &str, id: EntryId) {
        self.scopes[scope].insert(key.to_owned(), id);
    }

    /// Fixes the entry's type; on a conflict, returns the type it already has.
    pub(crate) fn declare(
        &mut self,
        id: EntryId,
        type_id: TypeId,
        type_name: &'static str,
    ) -> Result<(), &'static str> {
        let entry = &mut self.entries[id];
        match entry.declared {
            Some((t, _)) if t == type_id => Ok(()),
            Some((_, first)) => Err(first),
            None => {
                entry.declared = Some((type_id, type_name));
                Ok(())
            }
        }
    }

    /// Stores a text value that is converted on first typed read (SubTree literals).
    pub(crate) fn set_text(&mut self, id: EntryId, text: &str) {
        let entry = &mut self.entries[id];
        entry.value = Some(Box::new(text.to_owned()));
        entry.value_type = std::any::type_name::<String>();
    }

    pub(crate) fn with_value<T: 'static, R>(
        &mut self,
        id: EntryId,
        parse: Option<ParseFn>,
        f: impl FnOnce(&T) -> R,
    ) -> Result<R, BtErrorKind> {
        let entry = &mut self.entries[id];
        let Some(value) = entry.value.as_mut() else {
            return Err(BtErrorKind::EmptyEntry {
                port: entry.key.clone(),
                key: entry.key.clone(),
            });
        };
        if !value.is::<T>() {
            let converted = match (value.downcast_ref::<String>(), parse) {
                (Some(text), Some(parse)) => {
                    parse(text).map_err(|reason| BtErrorKind::BadValue {
                        port: entry.key.clone(),
                        text: text.clone(),
                        reason,
                    })?
                }
                _ => {
                    return Err(BtErrorKind::TypeMismatch {
                        name: entry.key.clone(),
                        expected: std::any::type_name::<T>(),
                        found: entry.value_type,
                    });
                }
            };
            if !converted.is::<T>() {
                return Err(BtErrorKind::TypeMismatch {
                    name: entry.key.clone(),
                    expected: std::any::type_name::<T>(),
                    found: entry.value_type,
                });
            }
            *value = converted;
            entry.value_type = std::any::type_name::<T>();
        }
        Ok(f(value.downcast_ref::<T>().expect("type checked above")))
    }

    pub(crate) fn write<T: 'static>(&mut self, id: EntryId, v: T) -> Result<(), BtErrorKind> {
        let entry = &mut self.entries[id];
        if let Some((t, name)) = entry.declared
            && t != TypeId::of::<T>()
        {
            return Err(BtErrorKind::TypeMismatch {
                name: entry.key.clone(),
                expected: std::any::type_name::<T>(),
                found: name,
            });
        }
        match entry.value.as_mut().and_then(|b| b.downcast_mut::<T>()) {
            Some(slot) => *slot = v,
            None => {
                entry.value = Some(Box::new(v));
                entry.value_type = std::any::type_name::<T>();
            }
        }
        Ok(())
    }

    /// Reads `key` of `scope` (a clone of its value).
    pub(crate) fn get<T: Clone + 'static>(
        &mut self,
        scope: usize,
        key: &str,
    ) -> Result<T, BtErrorKind> {
        let id = self
            .lookup(scope, key)
            .ok_or_else(|| BtErrorKind::EmptyEntry {
                port: key.to_owned(),
                key: key.to_owned(),
            })?;
        self.with_value(id, None, T::clone)
    }

    /// Writes `key` of `scope`, creating the entry if needed.
    pub(crate) fn set<T: 'static>(
        &mut self,
        scope: usize,
        key: &str,
        v: T,
    ) -> Result<(), BtErrorKind> {
        let id = self.entry(scope, key);
        self.write(id, v)
    }

    /// The keys visible in `scope`, sorted.
    pub(crate) fn keys(&self, scope: usize) -> Vec<&str> {
        let mut keys: Vec<&str> = self.scopes[scope].keys().map(String::as_str).collect();
        keys.sort_unstable();
        keys
    }
}

/// Access to one scope of a tree's blackboard from outside the tree (to seed inputs or
/// read results).
#[derive(Debug)]
pub struct BlackboardScope<'a> {
    pub(crate) bb: &'a mut Blackboard,
    pub(crate) scope: usize,
}

impl BlackboardScope<'_> {
    /// A clone of the value of `key`.
    pub fn get<T: Clone + 'static>(&mut self, key: &str) -> Result<T, BtErrorKind> {
        self.bb.get(self.scope, key)
    }

    /// Sets `key` (creating it if needed); a type other than the entry's declared type is
    /// an error.
    pub fn set<T: 'static>(&mut self, key: &str, value: T) -> Result<(), BtErrorKind> {
        self.bb.set(self.scope, key, value)
    }

    /// The keys of this scope, sorted.
    pub fn keys(&self) -> Vec<&str> {
        self.bb.keys(self.scope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typed_entries_reject_other_types_and_convert_text_once() {
        let mut bb = Blackboard::default();
        let s = bb.new_scope();
        bb.set(s, "n", 3_i32).unwrap();
        assert_eq!(bb.get::<i32>(s, "n").unwrap(), 3);
        assert!(matches!(
            bb.get::<f64>(s, "n"),
            Err(BtErrorKind::TypeMismatch { .. })
        ));
        let id = bb.entry(s, "t");
        bb.set_text(id, "2.5");
        let parse: ParseFn = |t| {
            t.parse::<f64>()
                .map(|v| Box::new(v) as Box<dyn Any>)
                .map_err(|e| e.to_string())
        };
        assert_eq!(bb.with_value(id, Some(parse), |v: &f64| *v).unwrap(), 2.5);
        assert_eq!(bb.get::<f64>(s, "t").unwrap(), 2.5);
        assert!(matches!(
            bb.get::<i32>(s, "missing"),
            Err(BtErrorKind::EmptyEntry { .. })
        ));
    }

    #[test]
    fn declared_type_is_enforced_on_write() {
        let mut bb = Blackboard::default();
        let s = bb.new_scope();
        let id = bb.entry(s, "x");
        bb.declare(id, TypeId::of::<u8>(), "u8").unwrap();
        assert_eq!(bb.declare(id, TypeId::of::<i8>(), "i8"), Err("u8"));
        assert!(bb.write(id, 1_i8).is_err());
        assert!(bb.write(id, 1_u8).is_ok());
    }
}

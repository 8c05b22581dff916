//! The blackboard: typed entries shared by the nodes of a tree, one scope per tree and
//! SubTree instance. Ports bound with `{key}` are resolved to entries when the tree is
//! built, so reading and writing them in a tick is an index, not a lookup.
//!
//! Every entry counts its writes (BehaviorTree.CPP's `sequence_id`), which is what
//! WasEntryUpdated, SkipUnlessUpdated and WaitValueUpdate compare; counting is one addition
//! per write, so trees that never ask pay nothing more.

use std::any::{Any, TypeId};
use std::collections::HashMap;
use std::fmt;

use crate::error::BtErrorKind;
use crate::ports::{CloneFn, ParseFn};

/// Index of an entry in a tree's blackboard.
pub(crate) type EntryId = usize;

/// The type a port fixed for an entry, with what the port knows how to do with it.
#[derive(Clone, Copy)]
pub(crate) struct Declared {
    pub(crate) type_id: TypeId,
    pub(crate) type_name: &'static str,
    pub(crate) parse: Option<ParseFn>,
    pub(crate) clone: Option<CloneFn>,
}

struct Entry {
    key: String,
    value: Option<Box<dyn Any>>,
    value_type: &'static str,
    declared: Option<Declared>,
    /// Writes since the entry was (re)created; 0 until the first.
    sequence_id: u64,
    /// Removed by UnsetBlackboard and not written since; `value` keeps its allocation for
    /// the next write but reads as empty.
    removed: bool,
}

impl Entry {
    fn written(&mut self) {
        if self.removed {
            self.removed = false;
            self.sequence_id = 0;
        }
        self.sequence_id += 1;
    }

    fn mismatch<T: 'static>(&self) -> BtErrorKind {
        BtErrorKind::TypeMismatch {
            name: self.key.clone(),
            expected: std::any::type_name::<T>(),
            found: self.value_type,
        }
    }

    /// The text of an entry that a `String` port declared, converted by `parse` (a port of
    /// another type reading it, as BehaviorTree.CPP's `convertFromString`); the entry keeps
    /// its text for the string ports.
    #[cold]
    fn converted(&self, parse: Option<ParseFn>) -> Result<Box<dyn Any>, BtErrorKind> {
        let Some(value) = self.value.as_ref().filter(|_| !self.removed) else {
            return Err(BtErrorKind::EmptyEntry {
                port: self.key.clone(),
                key: self.key.clone(),
            });
        };
        let (Some(text), Some(parse)) = (value.downcast_ref::<String>(), parse) else {
            return Err(BtErrorKind::TypeMismatch {
                name: self.key.clone(),
                expected: "a type that converts from text",
                found: self.value_type,
            });
        };
        parse(text).map_err(|reason| BtErrorKind::BadValue {
            port: self.key.clone(),
            text: text.clone(),
            reason,
        })
    }

    /// The value as a `T`, converting text once with `parse` (or the declared type's
    /// parser) when it holds text.
    fn typed_mut<T: 'static>(&mut self, parse: Option<ParseFn>) -> Result<&mut T, BtErrorKind> {
        let parse = parse.or(self.declared.and_then(|d| d.parse));
        let Some(value) = self.value.as_mut().filter(|_| !self.removed) else {
            return Err(BtErrorKind::EmptyEntry {
                port: self.key.clone(),
                key: self.key.clone(),
            });
        };
        if !value.is::<T>() {
            let converted = match (value.downcast_ref::<String>(), parse) {
                (Some(text), Some(parse)) => {
                    parse(text).map_err(|reason| BtErrorKind::BadValue {
                        port: self.key.clone(),
                        text: text.clone(),
                        reason,
                    })?
                }
                _ => return Err(self.mismatch::<T>()),
            };
            if !converted.is::<T>() {
                return Err(self.mismatch::<T>());
            }
            *value = converted;
            self.value_type = std::any::type_name::<T>();
        }
        let value = self.value.as_mut().expect("checked above");
        Ok(value.downcast_mut::<T>().expect("type checked above"))
    }
}

/// A read-only view of one entry (see [`Blackboard::peek`]).
pub(crate) struct EntryView<'a> {
    pub(crate) value: Option<&'a dyn Any>,
    pub(crate) declared: Option<TypeId>,
    pub(crate) value_type: &'static str,
}

/// All entries of one tree, and which key means which entry in each scope.
#[derive(Default)]
pub struct Blackboard {
    entries: Vec<Entry>,
    scopes: Vec<HashMap<String, EntryId>>,
    /// For each scope, the parent scope its keys fall through to (`_autoremap`).
    autoremap: Vec<Option<usize>>,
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
        self.autoremap.push(None);
        self.scopes.len() - 1
    }

    /// Makes the keys of `scope` that it does not define, except private ones (starting
    /// with `_`), mean the keys of `parent` (BehaviorTree.CPP's `_autoremap`).
    pub(crate) fn set_autoremap(&mut self, scope: usize, parent: usize) {
        self.autoremap[scope] = Some(parent);
    }

    pub(crate) fn lookup(&self, scope: usize, key: &str) -> Option<EntryId> {
        if let Some(root_key) = key.strip_prefix('@') {
            return self.lookup(0, root_key);
        }
        match self.scopes[scope].get(key) {
            Some(id) => Some(*id),
            None => match self.autoremap[scope] {
                Some(parent) if !key.starts_with('_') => self.lookup(parent, key),
                _ => None,
            },
        }
    }

    /// The entry for `key` in `scope`, created (empty, untyped) if needed. `@key` is `key`
    /// of the root scope; in an autoremapped scope, a new public key is created in the
    /// parent scope.
    pub(crate) fn entry(&mut self, scope: usize, key: &str) -> EntryId {
        if let Some(root_key) = key.strip_prefix('@') {
            return self.entry(0, root_key);
        }
        if let Some(id) = self.lookup(scope, key) {
            return id;
        }
        if let Some(parent) = self.autoremap[scope]
            && !key.starts_with('_')
        {
            let id = self.entry(parent, key);
            self.alias(scope, key, id);
            return id;
        }
        self.entries.push(Entry {
            key: key.to_owned(),
            value: None,
            value_type: "nothing",
            declared: None,
            sequence_id: 0,
            removed: false,
        });
        let id = self.entries.len() - 1;
        self.scopes[scope].insert(key.to_owned(), id);
        id
    }

    /// What a script sees of an entry: its value (None if empty or removed), the
    /// type a port declared for it, and the name of the type it holds.
    pub(crate) fn peek(&self, id: EntryId) -> EntryView<'_> {
        let e = &self.entries[id];
        EntryView {
            value: e.value.as_deref().filter(|_| !e.removed),
            declared: e.declared.map(|d| d.type_id),
            value_type: e.value_type,
        }
    }

    /// Writes an entry through `write`, which gets its value slot (which may hold a value
    /// of a removed entry, to reuse its allocation) and returns the name of the type it
    /// stored; counts the write.
    pub(crate) fn update<E>(
        &mut self,
        id: EntryId,
        write: impl FnOnce(&mut Option<Box<dyn Any>>) -> Result<&'static str, E>,
    ) -> Result<(), E> {
        let e = &mut self.entries[id];
        e.value_type = write(&mut e.value)?;
        e.written();
        Ok(())
    }

    /// Makes `key` in `scope` refer to an existing entry (SubTree remapping).
    pub(crate) fn alias(&mut self, scope: usize, key: &str, id: EntryId) {
        self.scopes[scope].insert(key.to_owned(), id);
    }

    /// Fixes the entry's type; on a conflict, returns the type it already has.
    pub(crate) fn declare(&mut self, id: EntryId, declared: Declared) -> Result<(), &'static str> {
        let entry = &mut self.entries[id];
        match &mut entry.declared {
            Some(first) if first.type_id == declared.type_id => {
                first.parse = first.parse.or(declared.parse);
                first.clone = first.clone.or(declared.clone);
                Ok(())
            }
            // A string entry may feed a port of a type that converts from text, as in
            // BehaviorTree.CPP; it stays a string (see `with_value`).
            Some(first) if first.type_id == TypeId::of::<String>() && declared.parse.is_some() => {
                Ok(())
            }
            Some(first) => Err(first.type_name),
            None => {
                entry.declared = Some(declared);
                Ok(())
            }
        }
    }

    /// Stores a text value that is converted on first typed read (SubTree literals).
    pub(crate) fn set_text(&mut self, id: EntryId, text: &str) {
        let entry = &mut self.entries[id];
        entry.value = Some(Box::new(text.to_owned()));
        entry.value_type = std::any::type_name::<String>();
        entry.written();
    }

    /// Writes text the way BehaviorTree.CPP's SetBlackboard does: parsed into the entry's
    /// declared type when a port declared one that can be written as text, kept as text
    /// otherwise (and converted on first typed read).
    pub(crate) fn write_text(&mut self, id: EntryId, text: &str) -> Result<(), BtErrorKind> {
        let entry = &mut self.entries[id];
        match entry.declared {
            Some(d) if d.type_id != TypeId::of::<String>() => {
                let Some(parse) = d.parse else {
                    return Err(BtErrorKind::TypeMismatch {
                        name: entry.key.clone(),
                        expected: d.type_name,
                        found: std::any::type_name::<String>(),
                    });
                };
                let value = parse(text).map_err(|reason| BtErrorKind::BadValue {
                    port: entry.key.clone(),
                    text: text.to_owned(),
                    reason,
                })?;
                entry.value = Some(value);
                entry.value_type = d.type_name;
                entry.written();
                Ok(())
            }
            _ => {
                let text_entry = entry
                    .value
                    .as_mut()
                    .and_then(|v| v.downcast_mut::<String>());
                match text_entry {
                    Some(current) => {
                        current.clear();
                        current.push_str(text);
                    }
                    None => {
                        entry.value = Some(Box::new(text.to_owned()));
                        entry.value_type = std::any::type_name::<String>();
                    }
                }
                entry.written();
                Ok(())
            }
        }
    }

    /// Copies the value of `from` into `to` (SetBlackboard with `value="{key}"`). False when
    /// `from` is empty. The type must be one a port of either entry can clone (any type
    /// given to [`crate::input_port`]) or text.
    pub(crate) fn copy(&mut self, from: EntryId, to: EntryId) -> Result<bool, BtErrorKind> {
        let source = &self.entries[from];
        let Some(value) = source.value.as_ref().filter(|_| !source.removed) else {
            return Ok(false);
        };
        if let Some(text) = value.downcast_ref::<String>() {
            let text = text.clone();
            self.write_text(to, &text)?;
            return Ok(true);
        }
        let clone = [&self.entries[from], &self.entries[to]]
            .iter()
            .filter_map(|e| e.declared)
            .find(|d| d.type_id == (**value).type_id())
            .and_then(|d| d.clone);
        let Some(clone) = clone else {
            return Err(BtErrorKind::Logic(format!(
                "cannot copy `{}`: its type {} is not one a text port declares, so it cannot                  be cloned",
                source.key, source.value_type
            )));
        };
        let copied = clone(&**value);
        let value_type = source.value_type;
        let target = &mut self.entries[to];
        if let Some(d) = target.declared
            && d.type_id != (*copied).type_id()
        {
            return Err(BtErrorKind::TypeMismatch {
                name: target.key.clone(),
                expected: d.type_name,
                found: value_type,
            });
        }
        target.value = Some(copied);
        target.value_type = value_type;
        target.written();
        Ok(true)
    }

    /// Empties the entry (UnsetBlackboard): it reads as missing until written again, and
    /// its write count starts over.
    pub(crate) fn unset(&mut self, id: EntryId) {
        self.entries[id].removed = true;
    }

    /// The entry's write count, or None when it was removed and not written since.
    pub(crate) fn sequence_id(&self, id: EntryId) -> Option<u64> {
        let entry = &self.entries[id];
        (!entry.removed).then_some(entry.sequence_id)
    }

    pub(crate) fn with_value<T: 'static, R>(
        &mut self,
        id: EntryId,
        parse: Option<ParseFn>,
        f: impl FnOnce(&T) -> R,
    ) -> Result<R, BtErrorKind> {
        let entry = &mut self.entries[id];
        if TypeId::of::<T>() != TypeId::of::<String>()
            && entry
                .declared
                .is_some_and(|d| d.type_id == TypeId::of::<String>())
        {
            let value = entry.converted(parse)?;
            return value
                .downcast_ref::<T>()
                .map(f)
                .ok_or_else(|| entry.mismatch::<T>());
        }
        // A number a script wrote reads as text like BehaviorTree.CPP's `getInput<string>`
        // (the check is a constant for every other `T`).
        if TypeId::of::<T>() == TypeId::of::<String>()
            && let Some(text) = entry
                .value
                .as_deref()
                .filter(|_| !entry.removed)
                .and_then(crate::script::number_text)
        {
            let text: &dyn Any = &text;
            return Ok(f(text.downcast_ref::<T>().expect("T is String")));
        }
        entry.typed_mut(parse).map(|v| f(v))
    }

    /// Like [`Blackboard::with_value`], with the value mutable in place; not counted as a
    /// write (BehaviorTree.CPP's locked port content, through which a loop pops its queue).
    pub(crate) fn with_value_mut<T: 'static, R>(
        &mut self,
        id: EntryId,
        parse: Option<ParseFn>,
        f: impl FnOnce(&mut T) -> R,
    ) -> Result<R, BtErrorKind> {
        self.entries[id].typed_mut(parse).map(f)
    }

    pub(crate) fn write<T: 'static>(&mut self, id: EntryId, v: T) -> Result<(), BtErrorKind> {
        let entry = &mut self.entries[id];
        if let Some(d) = entry.declared
            && d.type_id != TypeId::of::<T>()
        {
            return Err(BtErrorKind::TypeMismatch {
                name: entry.key.clone(),
                expected: std::any::type_name::<T>(),
                found: d.type_name,
            });
        }
        match entry.value.as_mut().and_then(|b| b.downcast_mut::<T>()) {
            Some(slot) => *slot = v,
            None => {
                entry.value = Some(Box::new(v));
                entry.value_type = std::any::type_name::<T>();
            }
        }
        entry.written();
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

    /// How many times `key` was written since it was created (BehaviorTree.CPP's
    /// `sequence_id`); None when there is no such entry or it was removed since.
    pub fn sequence_id(&self, key: &str) -> Option<u64> {
        self.bb
            .lookup(self.scope, key)
            .and_then(|id| self.bb.sequence_id(id))
    }

    /// Removes the value of `key` (as UnsetBlackboard does); nothing happens when there is
    /// no such entry.
    pub fn unset(&mut self, key: &str) {
        if let Some(id) = self.bb.lookup(self.scope, key) {
            self.bb.unset(id);
        }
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
        let declared = |type_id, type_name| Declared {
            type_id,
            type_name,
            parse: None,
            clone: None,
        };
        bb.declare(id, declared(TypeId::of::<u8>(), "u8")).unwrap();
        assert_eq!(
            bb.declare(id, declared(TypeId::of::<i8>(), "i8")),
            Err("u8")
        );
        assert!(bb.write(id, 1_i8).is_err());
        assert!(bb.write(id, 1_u8).is_ok());
    }

    #[test]
    fn writes_are_counted_and_removal_starts_the_count_over() {
        let mut bb = Blackboard::default();
        let s = bb.new_scope();
        let id = bb.entry(s, "x");
        assert_eq!(bb.sequence_id(id), Some(0));
        bb.write(id, 1_i32).unwrap();
        bb.write(id, 2_i32).unwrap();
        bb.with_value_mut(id, None, |v: &mut i32| *v += 1).unwrap();
        assert_eq!(
            bb.sequence_id(id),
            Some(2),
            "in-place access is not a write"
        );
        bb.unset(id);
        assert_eq!(bb.sequence_id(id), None);
        assert!(matches!(
            bb.get::<i32>(s, "x"),
            Err(BtErrorKind::EmptyEntry { .. })
        ));
        bb.write_text(id, "7").unwrap();
        assert_eq!(bb.sequence_id(id), Some(1));
    }

    #[test]
    fn text_is_parsed_into_the_declared_type_and_copies_need_a_clone() {
        let mut bb = Blackboard::default();
        let s = bb.new_scope();
        let n = bb.entry(s, "n");
        let parse: ParseFn = |t| {
            t.parse::<i32>()
                .map(|v| Box::new(v) as Box<dyn Any>)
                .map_err(|e| e.to_string())
        };
        let clone: CloneFn = |v| Box::new(*v.downcast_ref::<i32>().unwrap());
        let declared = Declared {
            type_id: TypeId::of::<i32>(),
            type_name: "i32",
            parse: Some(parse),
            clone: Some(clone),
        };
        bb.declare(n, declared).unwrap();
        bb.write_text(n, "41").unwrap();
        assert_eq!(bb.get::<i32>(s, "n").unwrap(), 41);
        assert!(matches!(
            bb.write_text(n, "x"),
            Err(BtErrorKind::BadValue { .. })
        ));
        let m = bb.entry(s, "m");
        assert!(!bb.copy(m, n).unwrap(), "an empty source copies nothing");
        assert!(bb.copy(n, m).unwrap());
        assert_eq!(bb.get::<i32>(s, "m").unwrap(), 41);
        let plain = bb.entry(s, "plain");
        bb.write(plain, 1_u8).unwrap();
        assert!(matches!(bb.copy(plain, m), Err(BtErrorKind::Logic(_))));
    }
}

//! Reader of Cassandra's `.pomdp` format, with the whole grammar: named or numbered states,
//! actions and observations, `*` wildcards, single entries, rows and matrices, `identity`,
//! `uniform` and `reset`, every `start` form, comments and later entries overriding
//! earlier ones. The format is token based: line breaks are ordinary white space.

use std::collections::BTreeMap;

use super::table::{Labels, ModelError, TableModel, TableParts};

/// A `.pomdp` file could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParseError {
    /// The text does not follow the grammar.
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        /// 1-based line of the offending token.
        line: usize,
        /// 1-based column of the offending token.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// The text parses but the model is inconsistent (for example a row not summing to 1).
    #[error("{0}")]
    Model(#[from] ModelError),
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Word(String),
    Number(f64, String),
    Colon,
}

#[derive(Debug, Clone)]
struct Token {
    tok: Tok,
    line: usize,
    column: usize,
}

fn lex(text: &str) -> Result<Vec<Token>, ParseError> {
    let mut tokens = Vec::new();
    for (l, raw_line) in text.lines().enumerate() {
        let line_text = raw_line.split('#').next().unwrap_or("");
        let chars: Vec<(usize, char)> = line_text.char_indices().collect();
        let mut i = 0;
        while i < chars.len() {
            let (start, c) = chars[i];
            let column = line_text[..start].chars().count() + 1;
            if c.is_whitespace() {
                i += 1;
                continue;
            }
            if c == ':' {
                tokens.push(Token {
                    tok: Tok::Colon,
                    line: l + 1,
                    column,
                });
                i += 1;
                continue;
            }
            let mut j = i;
            while j < chars.len() && !chars[j].1.is_whitespace() && chars[j].1 != ':' {
                j += 1;
            }
            let end = if j < chars.len() {
                chars[j].0
            } else {
                line_text.len()
            };
            let word = &line_text[start..end];
            let tok = if c.is_ascii_digit() || c == '.' || c == '-' || c == '+' {
                match word.parse::<f64>() {
                    Ok(v) if v.is_finite() => Tok::Number(v, word.to_string()),
                    _ => {
                        return Err(ParseError::Syntax {
                            line: l + 1,
                            column,
                            message: format!("'{word}' is not a number"),
                        });
                    }
                }
            } else if word == "*"
                || (c.is_alphabetic() || c == '_')
                    && word
                        .chars()
                        .all(|c| c.is_alphanumeric() || c == '_' || c == '-' || c == '.')
            {
                Tok::Word(word.to_string())
            } else {
                return Err(ParseError::Syntax {
                    line: l + 1,
                    column,
                    message: format!("unexpected '{word}'"),
                });
            };
            tokens.push(Token {
                tok,
                line: l + 1,
                column,
            });
            i = j;
        }
    }
    Ok(tokens)
}

const HEADERS: [&str; 9] = [
    "discount",
    "values",
    "states",
    "actions",
    "observations",
    "start",
    "T",
    "O",
    "R",
];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    State,
    Action,
    Observation,
}

impl Kind {
    fn noun(self) -> &'static str {
        match self {
            Kind::State => "state",
            Kind::Action => "action",
            Kind::Observation => "observation",
        }
    }
}

/// The two tables of probabilities, which `T:` and `O:` entries fill in one shape.
///
/// `T:` entries are Cassandra's production
///
/// ```text
/// trans_spec_tail : paction ':' state ':' state prob
///                 | paction ':' state u_matrix
///                 | paction ui_matrix
/// u_matrix        : 'uniform' | 'reset' | prob_matrix
/// ui_matrix       : 'uniform' | 'identity' | prob_matrix
/// ```
///
/// (action, start state, end state). `O:` entries are
///
/// ```text
/// obs_spec_tail : paction ':' state ':' obs prob
///               | paction ':' state u_matrix
///               | paction u_matrix
/// ```
///
/// (action, end state, observation), where a row takes `uniform` or probabilities
/// (`reset`, the start distribution over states, is no observation row and is refused) and
/// the whole matrix `uniform`, `identity` (as many observations as states) or
/// probabilities.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Table {
    /// `T:`, rows over end states.
    Transitions,
    /// `O:`, rows over observations.
    Observations,
}

impl Table {
    /// What a row's columns are.
    fn columns(self) -> Kind {
        match self {
            Table::Transitions => Kind::State,
            Table::Observations => Kind::Observation,
        }
    }
}

/// One `R:` entry; `None` is a wildcard. Later entries override earlier ones.
#[derive(Debug, Clone, Copy)]
struct RewardRule {
    action: usize,
    state: Option<usize>,
    next: Option<usize>,
    observation: Option<usize>,
    value: f64,
}

struct Parser {
    tokens: Vec<Token>,
    pos: usize,
    end_line: usize,
    discount: Option<f64>,
    cost: bool,
    states: Option<Labels>,
    actions: Option<Labels>,
    observations: Option<Labels>,
    start: Option<Vec<f64>>,
    transitions: Vec<BTreeMap<usize, f64>>,
    observation_rows: Vec<BTreeMap<usize, f64>>,
    rewards: Vec<RewardRule>,
}

/// Parses the text of a `.pomdp` file into a validated [`TableModel`].
pub fn parse_pomdp(text: &str) -> Result<TableModel, ParseError> {
    let tokens = lex(text)?;
    let mut p = Parser {
        tokens,
        pos: 0,
        end_line: text.lines().count().max(1),
        discount: None,
        cost: false,
        states: None,
        actions: None,
        observations: None,
        start: None,
        transitions: Vec::new(),
        observation_rows: Vec::new(),
        rewards: Vec::new(),
    };
    p.run()?;
    p.finish()
}

impl Parser {
    fn err_at(&self, pos: usize, message: impl Into<String>) -> ParseError {
        let (line, column) = match self.tokens.get(pos) {
            Some(t) => (t.line, t.column),
            None => (self.end_line, 1),
        };
        ParseError::Syntax {
            line,
            column,
            message: message.into(),
        }
    }

    fn err(&self, message: impl Into<String>) -> ParseError {
        self.err_at(self.pos, message)
    }

    fn peek(&self) -> Option<&Tok> {
        self.tokens.get(self.pos).map(|t| &t.tok)
    }

    /// Whether the next tokens begin a header: a word followed by ':' (names never are),
    /// or `start include` / `start exclude`.
    fn at_header(&self) -> bool {
        match (self.tokens.get(self.pos), self.tokens.get(self.pos + 1)) {
            (
                Some(Token {
                    tok: Tok::Word(w), ..
                }),
                Some(Token { tok: next, .. }),
            ) => {
                *next == Tok::Colon
                    || w == "start"
                        && matches!(next, Tok::Word(x) if x == "include" || x == "exclude")
            }
            _ => false,
        }
    }

    fn expect_colon(&mut self) -> Result<(), ParseError> {
        match self.peek() {
            Some(Tok::Colon) => {
                self.pos += 1;
                Ok(())
            }
            _ => Err(self.err("expected ':'")),
        }
    }

    fn colon_next(&mut self) -> bool {
        if self.peek() == Some(&Tok::Colon) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn number(&mut self) -> Result<f64, ParseError> {
        match self.peek() {
            Some(Tok::Number(v, _)) => {
                let v = *v;
                self.pos += 1;
                Ok(v)
            }
            Some(_) => Err(self.err("expected a number")),
            None => Err(self.err("expected a number, found the end of the file")),
        }
    }

    fn numbers(&mut self, n: usize) -> Result<Vec<f64>, ParseError> {
        (0..n).map(|_| self.number()).collect()
    }

    fn probability(&mut self) -> Result<f64, ParseError> {
        let at = self.pos;
        let v = self.number()?;
        if (0.0..=1.0).contains(&v) {
            Ok(v)
        } else {
            Err(self.err_at(at, format!("probability {v} is not in [0, 1]")))
        }
    }

    fn probabilities(&mut self, n: usize) -> Result<Vec<f64>, ParseError> {
        (0..n).map(|_| self.probability()).collect()
    }

    fn word_is(&self, w: &str) -> bool {
        matches!(self.peek(), Some(Tok::Word(x)) if x == w)
    }

    fn labels_of(&self, kind: Kind) -> Result<&Labels, ParseError> {
        let labels = match kind {
            Kind::State => &self.states,
            Kind::Action => &self.actions,
            Kind::Observation => &self.observations,
        };
        labels.as_ref().ok_or_else(|| {
            self.err(format!(
                "{}s must be declared before this line",
                kind.noun()
            ))
        })
    }

    /// A state, action or observation: a name, an index or `*` (all of them).
    fn entity(&mut self, kind: Kind) -> Result<Vec<usize>, ParseError> {
        let labels = self.labels_of(kind)?;
        let n = labels.len();
        let found = match self.peek() {
            Some(Tok::Word(w)) if w == "*" => Ok((0..n).collect()),
            Some(Tok::Word(w)) => match labels.index_of(w) {
                Some(i) if matches!(labels, Labels::Names(_)) => Ok(vec![i]),
                _ => Err(format!("unknown {} '{w}'", kind.noun())),
            },
            Some(Tok::Number(v, text)) => {
                if v.fract() == 0.0 && *v >= 0.0 && (*v as usize) < n {
                    Ok(vec![*v as usize])
                } else {
                    Err(format!("{} index {text} is not in 0..{n}", kind.noun()))
                }
            }
            _ => Err(format!("expected a {} name, index or '*'", kind.noun())),
        };
        match found {
            Ok(v) => {
                self.pos += 1;
                Ok(v)
            }
            Err(m) => Err(self.err(m)),
        }
    }

    fn wildcard(&self, set: &[usize], kind: Kind) -> Option<usize> {
        let n = match kind {
            Kind::State => self.states.as_ref().map_or(0, Labels::len),
            Kind::Action => self.actions.as_ref().map_or(0, Labels::len),
            Kind::Observation => self.observations.as_ref().map_or(0, Labels::len),
        };
        if set.len() == 1 && n != 1 {
            Some(set[0])
        } else {
            None
        }
    }

    fn declaration(&mut self) -> Result<Labels, ParseError> {
        match self.peek() {
            Some(Tok::Number(v, text)) => {
                if v.fract() == 0.0 && *v >= 1.0 {
                    let n = *v as usize;
                    self.pos += 1;
                    Ok(Labels::Count(n))
                } else {
                    Err(self.err(format!("'{text}' is not a positive count")))
                }
            }
            Some(Tok::Word(_)) => {
                let mut names = Vec::new();
                while !self.at_header() {
                    match self.peek() {
                        Some(Tok::Word(w)) if w != "*" => {
                            if names.contains(w) {
                                return Err(self.err(format!("name '{w}' is declared twice")));
                            }
                            names.push(w.clone());
                            self.pos += 1;
                        }
                        None => break,
                        _ => return Err(self.err("expected a name")),
                    }
                }
                Ok(Labels::Names(names))
            }
            _ => Err(self.err("expected a count or a list of names")),
        }
    }

    fn ensure_tables(&mut self) -> Result<(usize, usize, usize), ParseError> {
        let ns = self.labels_of(Kind::State)?.len();
        let na = self.labels_of(Kind::Action)?.len();
        let no = self.labels_of(Kind::Observation)?.len();
        if self.transitions.is_empty() {
            self.transitions = vec![BTreeMap::new(); na * ns];
            self.observation_rows = vec![BTreeMap::new(); na * ns];
        }
        Ok((ns, na, no))
    }

    fn run(&mut self) -> Result<(), ParseError> {
        while self.pos < self.tokens.len() {
            let at = self.pos;
            let Some(Tok::Word(head)) = self.peek().cloned() else {
                return Err(self.err("expected a header such as 'states:' or 'T:'"));
            };
            if !HEADERS.contains(&head.as_str()) {
                return Err(self.err(format!("unknown keyword '{head}'")));
            }
            self.pos += 1;
            if head == "start" && (self.word_is("include") || self.word_is("exclude")) {
                let include = self.word_is("include");
                self.pos += 1;
                self.expect_colon()?;
                self.start_list(include)?;
                continue;
            }
            self.expect_colon()?;
            match head.as_str() {
                "discount" => {
                    let v = self.number()?;
                    if !(0.0..=1.0).contains(&v) {
                        return Err(
                            self.err_at(self.pos - 1, format!("discount {v} is not in [0, 1]"))
                        );
                    }
                    self.discount = Some(v);
                }
                "values" => {
                    if self.word_is("reward") {
                        self.cost = false;
                    } else if self.word_is("cost") {
                        self.cost = true;
                    } else {
                        return Err(self.err("expected 'reward' or 'cost'"));
                    }
                    self.pos += 1;
                }
                "states" | "actions" | "observations" => {
                    if !self.transitions.is_empty() || self.start.is_some() {
                        return Err(self.err_at(at, format!("'{head}:' after the first entry")));
                    }
                    let labels = self.declaration()?;
                    match head.as_str() {
                        "states" => self.states = Some(labels),
                        "actions" => self.actions = Some(labels),
                        _ => self.observations = Some(labels),
                    }
                }
                "start" => self.start_plain()?,
                "T" => self.probability_entry(Table::Transitions)?,
                "O" => self.probability_entry(Table::Observations)?,
                _ => self.reward_entry()?,
            }
        }
        Ok(())
    }

    fn start_plain(&mut self) -> Result<(), ParseError> {
        let ns = self.labels_of(Kind::State)?.len();
        if self.word_is("uniform") {
            self.pos += 1;
            self.start = Some(vec![1.0 / ns as f64; ns]);
            return Ok(());
        }
        let first = self.pos;
        let mut count = 0;
        while self.pos + count < self.tokens.len() && {
            let saved = self.pos;
            self.pos += count;
            let h = self.at_header();
            self.pos = saved;
            !h
        } {
            count += 1;
        }
        let all_numbers = (0..count).all(|k| matches!(self.tokens[first + k].tok, Tok::Number(..)));
        if count == ns && all_numbers {
            self.start = Some(self.probabilities(ns)?);
        } else if count == 1 {
            let s = self.entity(Kind::State)?;
            let mut b = vec![0.0; ns];
            let share = 1.0 / s.len() as f64;
            for i in s {
                b[i] = share;
            }
            self.start = Some(b);
        } else {
            return Err(self.err(format!(
                "'start:' takes 'uniform', one state or {ns} probabilities, found {count} items"
            )));
        }
        Ok(())
    }

    fn start_list(&mut self, include: bool) -> Result<(), ParseError> {
        let ns = self.labels_of(Kind::State)?.len();
        let mut chosen = vec![!include; ns];
        let mut any = false;
        while self.pos < self.tokens.len() && !self.at_header() {
            for s in self.entity(Kind::State)? {
                chosen[s] = include;
            }
            any = true;
        }
        if !any {
            return Err(self.err("expected a list of states"));
        }
        let n = chosen.iter().filter(|&&c| c).count();
        if n == 0 {
            return Err(self.err("the start list leaves no state"));
        }
        self.start = Some(
            chosen
                .iter()
                .map(|&c| if c { 1.0 / n as f64 } else { 0.0 })
                .collect(),
        );
        Ok(())
    }

    fn reset_row(&self, ns: usize) -> Vec<f64> {
        self.start
            .clone()
            .unwrap_or_else(|| vec![1.0 / ns as f64; ns])
    }

    fn set_row(row: &mut BTreeMap<usize, f64>, values: &[f64]) {
        row.clear();
        for (i, &v) in values.iter().enumerate() {
            if v != 0.0 {
                row.insert(i, v);
            }
        }
    }

    fn set_entry(row: &mut BTreeMap<usize, f64>, i: usize, v: f64) {
        if v == 0.0 {
            row.remove(&i);
        } else {
            row.insert(i, v);
        }
    }

    /// A `T:` or `O:` entry after its keyword and colon, into `table` (the productions are
    /// in [`Table`]'s docs). Both follow one shape: an action, then either a whole matrix,
    /// or `: row` and the row's distribution, or `: row : column` and one probability.
    fn probability_entry(&mut self, table: Table) -> Result<(), ParseError> {
        let (ns, _, no) = self.ensure_tables()?;
        let columns = match table {
            Table::Transitions => ns,
            Table::Observations => no,
        };
        let actions = self.entity(Kind::Action)?;
        if !self.colon_next() {
            let matrix = self.probability_matrix(ns, columns)?;
            let rows = self.rows_mut(table);
            for &a in &actions {
                for (s, row) in matrix.iter().enumerate() {
                    Self::set_row(&mut rows[a * ns + s], row);
                }
            }
            return Ok(());
        }
        let states = self.entity(Kind::State)?;
        if !self.colon_next() {
            let row = self.probability_row(ns, columns, table)?;
            let rows = self.rows_mut(table);
            for &a in &actions {
                for &s in &states {
                    Self::set_row(&mut rows[a * ns + s], &row);
                }
            }
            return Ok(());
        }
        let targets = self.entity(table.columns())?;
        let p = self.probability()?;
        let rows = self.rows_mut(table);
        for &a in &actions {
            for &s in &states {
                for &t in &targets {
                    Self::set_entry(&mut rows[a * ns + s], t, p);
                }
            }
        }
        Ok(())
    }

    /// The rows of `table`, indexed `action * states + state`.
    fn rows_mut(&mut self, table: Table) -> &mut [BTreeMap<usize, f64>] {
        match table {
            Table::Transitions => &mut self.transitions,
            Table::Observations => &mut self.observation_rows,
        }
    }

    /// A whole matrix of `rows` rows over `columns` columns: `uniform`, `identity` (a
    /// square matrix only) or `rows * columns` probabilities, row by row.
    fn probability_matrix(
        &mut self,
        rows: usize,
        columns: usize,
    ) -> Result<Vec<Vec<f64>>, ParseError> {
        if self.word_is("uniform") {
            self.pos += 1;
            Ok(vec![vec![1.0 / columns as f64; columns]; rows])
        } else if self.word_is("identity") {
            if rows != columns {
                return Err(self.err("'identity' needs as many observations as states"));
            }
            self.pos += 1;
            Ok((0..rows)
                .map(|r| (0..columns).map(|c| f64::from(u8::from(r == c))).collect())
                .collect())
        } else {
            let flat = self.probabilities(rows * columns)?;
            Ok(flat.chunks(columns).map(<[f64]>::to_vec).collect())
        }
    }

    /// One row over `columns` columns: `uniform`, `reset` (where `table` takes it: the
    /// start distribution over the `states` states) or `columns` probabilities.
    fn probability_row(
        &mut self,
        states: usize,
        columns: usize,
        table: Table,
    ) -> Result<Vec<f64>, ParseError> {
        if self.word_is("uniform") {
            self.pos += 1;
            Ok(vec![1.0 / columns as f64; columns])
        } else if table == Table::Transitions && self.word_is("reset") {
            self.pos += 1;
            Ok(self.reset_row(states))
        } else {
            self.probabilities(columns)
        }
    }

    /// An `R:` entry after its keyword and colon, Cassandra's production
    ///
    /// ```text
    /// reward_spec_tail : paction ':' state ':' state ':' obs number
    ///                  | paction ':' state ':' state num_matrix
    ///                  | paction ':' state num_matrix
    /// ```
    ///
    /// (action, start state, end state, observation): one value, a row over observations,
    /// or a matrix over end states and observations.
    fn reward_entry(&mut self) -> Result<(), ParseError> {
        let (ns, _, no) = self.ensure_tables()?;
        let actions = self.entity(Kind::Action)?;
        self.expect_colon()?;
        let states = self.entity(Kind::State)?;
        let state = self.wildcard(&states, Kind::State);
        let push = |rules: &mut Vec<RewardRule>, next, observation, value| {
            for &action in &actions {
                for &s in &states {
                    let state = state.map(|_| s);
                    rules.push(RewardRule {
                        action,
                        state,
                        next,
                        observation,
                        value,
                    });
                }
            }
        };
        if !self.colon_next() {
            let flat = self.numbers(ns * no)?;
            for e in 0..ns {
                for o in 0..no {
                    push(&mut self.rewards, Some(e), Some(o), flat[e * no + o]);
                }
            }
            return Ok(());
        }
        let ends = self.entity(Kind::State)?;
        let next = self.wildcard(&ends, Kind::State);
        if !self.colon_next() {
            let row = self.numbers(no)?;
            for &e in &ends {
                for (o, &v) in row.iter().enumerate() {
                    push(&mut self.rewards, next.map(|_| e), Some(o), v);
                }
                if next.is_none() {
                    break;
                }
            }
            return Ok(());
        }
        let observations = self.entity(Kind::Observation)?;
        let observation = self.wildcard(&observations, Kind::Observation);
        let v = self.number()?;
        for &e in &ends {
            for &o in &observations {
                push(
                    &mut self.rewards,
                    next.map(|_| e),
                    observation.map(|_| o),
                    v,
                );
                if observation.is_none() {
                    break;
                }
            }
            if next.is_none() {
                break;
            }
        }
        Ok(())
    }

    fn finish(self) -> Result<TableModel, ParseError> {
        let missing = |what: &str| ParseError::Syntax {
            line: self.end_line,
            column: 1,
            message: format!("the file declares no '{what}:'"),
        };
        let discount = self.discount.ok_or_else(|| missing("discount"))?;
        let states = self.states.clone().ok_or_else(|| missing("states"))?;
        let actions = self.actions.clone().ok_or_else(|| missing("actions"))?;
        let observations = self
            .observations
            .clone()
            .ok_or_else(|| missing("observations"))?;
        let (ns, na) = (states.len(), actions.len());
        let (transitions, observation_rows) = if self.transitions.is_empty() {
            (
                vec![BTreeMap::new(); na * ns],
                vec![BTreeMap::new(); na * ns],
            )
        } else {
            (self.transitions, self.observation_rows)
        };
        let to_rows = |rows: Vec<BTreeMap<usize, f64>>| -> Vec<Vec<(usize, f64)>> {
            rows.into_iter().map(|r| r.into_iter().collect()).collect()
        };
        let transitions = to_rows(transitions);
        let observations_table = to_rows(observation_rows);
        let sign = if self.cost { -1.0 } else { 1.0 };
        let mut rewards = vec![0.0; na * ns];
        let mut relevant: Vec<RewardRule> = Vec::new();
        for a in 0..na {
            for s in 0..ns {
                relevant.clear();
                relevant.extend(
                    self.rewards
                        .iter()
                        .filter(|r| r.action == a && r.state.is_none_or(|x| x == s))
                        .copied(),
                );
                let Some(last) = relevant.last() else {
                    continue;
                };
                let value = if last.next.is_none() && last.observation.is_none() {
                    last.value
                } else {
                    let mut total = 0.0;
                    for &(e, p) in &transitions[a * ns + s] {
                        for &(o, q) in &observations_table[a * ns + e] {
                            let v = relevant
                                .iter()
                                .rev()
                                .find(|r| {
                                    r.next.is_none_or(|x| x == e)
                                        && r.observation.is_none_or(|x| x == o)
                                })
                                .map_or(0.0, |r| r.value);
                            total += p * q * v;
                        }
                    }
                    total
                };
                rewards[a * ns + s] = sign * value;
            }
        }
        let initial = self.start.unwrap_or_else(|| vec![1.0 / ns as f64; ns]);
        Ok(TableModel::new(TableParts {
            states,
            actions,
            observations,
            discount,
            transitions,
            observations_table,
            rewards,
            initial,
        })?)
    }
}

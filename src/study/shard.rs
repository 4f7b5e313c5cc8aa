//! A study cut into parts for a cluster's scheduler (issue 17; docs/studies/cluster.md):
//! `--shard I/N` runs the I-th of N contiguous blocks of the plan, and `--list` prints one
//! command per run, the run k of n being `--shard k/n`, so a job array of n tasks and the
//! list are the same cut.
//!
//! Blocks rather than every N-th run: the runs that share a specimen (one profile, method
//! and seed at several normal stresses) lie together in plan order, and the genesis is most
//! of a run's cost (`specimens`), so a block builds each of its specimens once where a
//! stride would build every specimen in every part.

use std::ops::Range;

/// Part `index` (1-based) of `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// `I/N` with 1 ≤ I ≤ N. The error says what is wrong with the value and the allowed
    /// range; the caller names the flag.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let form = "expected I/N, part I of N, with 1 ≤ I ≤ N (e.g. 1/4)";
        let (i, n) = text
            .split_once('/')
            .ok_or_else(|| format!("{text:?} is not of the form I/N: {form}"))?;
        let number = |s: &str, what: &str| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| format!("{what} = {s:?} is not a whole number: {form}"))
        };
        let (index, count) = (number(i, "I")?, number(n, "N")?);
        if count == 0 {
            return Err(format!("N = 0 is out of range: N ≥ 1 ({form})"));
        }
        if index == 0 || index > count {
            return Err(format!("I = {index} is out of range: 1 ≤ I ≤ N = {count}"));
        }
        Ok(Shard { index, count })
    }

    /// The plan indices of this part of `runs` runs: block I of N, the blocks as even as
    /// whole runs allow (sizes differ by at most one); empty when N exceeds the runs.
    pub fn runs(&self, runs: usize) -> Range<usize> {
        let edge = |k: usize| k * runs / self.count;
        edge(self.index - 1)..edge(self.index)
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One shell command per run, in plan order: `EXE study SPEC --quality Q --out OUT --shard
/// k/n`. The words are quoted for a POSIX shell, so a line can be given to `sh -c`, GNU
/// parallel or a job script as it is.
pub fn commands(exe: &str, spec: &str, quality: &str, out: &str, runs: usize) -> Vec<String> {
    let head = [exe, "study", spec, "--quality", quality, "--out", out]
        .map(shell_word)
        .join(" ");
    (1..=runs)
        .map(|k| format!("{head} --shard {k}/{runs}"))
        .collect()
}

/// `word` as one word of a POSIX shell: as it is when it holds only characters no shell
/// treats specially, else in single quotes (a quote inside as `'\''`).
pub fn shell_word(word: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "_-./=:+@%,".contains(c);
    if !word.is_empty() && word.chars().all(plain) {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_cover_the_plan_once_in_order_and_one_run_each_when_n_is_the_run_count() {
        for runs in 0..12 {
            for count in 1..15 {
                let mut next = 0;
                for index in 1..=count {
                    let r = Shard { index, count }.runs(runs);
                    assert_eq!(r.start, next, "{index}/{count} of {runs}");
                    assert!(r.len() <= runs.div_ceil(count));
                    next = r.end;
                }
                assert_eq!(next, runs);
            }
            for k in 1..=runs {
                assert_eq!(
                    Shard {
                        index: k,
                        count: runs
                    }
                    .runs(runs),
                    k - 1..k
                );
            }
        }
    }

    #[test]
    fn bad_parts_are_refused_with_the_value_and_the_range() {
        assert_eq!(Shard::parse("2/3"), Ok(Shard { index: 2, count: 3 }));
        for (bad, needle) in [
            ("0/2", "I = 0 is out of range: 1 ≤ I ≤ N = 2"),
            ("3/2", "I = 3 is out of range: 1 ≤ I ≤ N = 2"),
            ("1/0", "N = 0 is out of range: N ≥ 1"),
            ("x", "\"x\" is not of the form I/N"),
            ("a/2", "I = \"a\" is not a whole number"),
            ("-1/2", "I = \"-1\" is not a whole number"),
        ] {
            let e = Shard::parse(bad).unwrap_err();
            assert!(e.contains(needle), "{bad}: {e}");
        }
    }

    #[test]
    fn commands_are_shell_words() {
        assert_eq!(shell_word("out/study-ci"), "out/study-ci");
        assert_eq!(shell_word("my study's dir"), r"'my study'\''s dir'");
        assert_eq!(shell_word(""), "''");
        let c = commands("/bin/shearbox", "ci", "draft", "/tmp/a b", 2);
        assert_eq!(
            c,
            [
                "/bin/shearbox study ci --quality draft --out '/tmp/a b' --shard 1/2",
                "/bin/shearbox study ci --quality draft --out '/tmp/a b' --shard 2/2",
            ]
        );
    }
}

//! Which grid points a shard runs: `--shard K/N` and `--shard env/N`.
//!
//! **Strided split.** Grid point `i` (counted from 0 in the row order of
//! `sweep.csv`) belongs to shard `(i mod N) + 1`. Along a sweep the cost of
//! a point changes steadily with the swept value (a smaller pitch reaches
//! its contact sooner), so contiguous blocks would give one shard all the
//! slow points; strides give every shard the same mix. Shard `K` of `N`
//! holds `ceil((grid - K + 1) / N)` points; shards differ by at most one.
//!
//! **K counts from 1**, and `N` is at most the grid size (every shard has a
//! point). `--shard env/N` reads `K` from the environment:
//!
//! - `SLURM_ARRAY_TASK_ID`, taken as it is: submit the array as
//!   `sbatch --array=1-N` (`docs/cluster/sweep.sbatch`);
//! - else `JOB_COMPLETION_INDEX` **plus one**: a Kubernetes Indexed Job
//!   with `completions: N` numbers its pods 0 to N − 1
//!   (`docs/cluster/sweep-job.yaml`).
//!
//! When both are set, `SLURM_ARRAY_TASK_ID` wins (a Slurm task started
//! inside a pod is a Slurm task). A missing variable, one that is not a
//! whole number or one out of range is an error naming it.

/// Environment variable of a Slurm array task's index (1 to N here).
pub const SLURM_VAR: &str = "SLURM_ARRAY_TASK_ID";
/// Environment variable of a Kubernetes Indexed Job pod's index (0 to N − 1).
pub const KUBERNETES_VAR: &str = "JOB_COMPLETION_INDEX";

/// One shard: the `k`-th (from 1) of `n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, 1 to `n`.
    pub k: usize,
    /// How many shards.
    pub n: usize,
}

/// `--shard` as given: `K/N`, or `env/N` with `K` from the environment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShardSpec {
    /// `K/N`.
    Fixed(Shard),
    /// `env/N`.
    Env {
        /// How many shards.
        n: usize,
    },
}

/// Why `--shard` cannot be used.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum ShardError {
    /// `env/N` and neither variable is set.
    #[error(
        "--shard env/{n}: neither {SLURM_VAR} (Slurm job arrays) nor {KUBERNETES_VAR} (Kubernetes Indexed \
         Jobs) is set; give --shard K/{n} outside a job array"
    )]
    NoVariable {
        /// How many shards.
        n: usize,
    },
    /// A variable that is not a whole number.
    #[error("--shard env/{n}: {var}={value:?} is not a whole number")]
    NotANumber {
        /// How many shards.
        n: usize,
        /// The variable.
        var: &'static str,
        /// Its value.
        value: String,
    },
    /// A variable out of range.
    #[error("--shard env/{n}: {var}={value} is out of range {range}; {hint}")]
    VariableOutOfRange {
        /// How many shards.
        n: usize,
        /// The variable.
        var: &'static str,
        /// Its value.
        value: usize,
        /// The allowed values.
        range: String,
        /// How to submit the array.
        hint: String,
    },
    /// `K` out of `1..=N`.
    #[error("--shard {k}/{n}: K counts from 1 and is at most N")]
    KOutOfRange {
        /// Which shard.
        k: usize,
        /// How many shards.
        n: usize,
    },
    /// More shards than grid points.
    #[error("--shard {k}/{n}: the grid has {grid} points, so at most {grid} shards")]
    TooManyShards {
        /// Which shard.
        k: usize,
        /// How many shards.
        n: usize,
        /// The grid size.
        grid: usize,
    },
}

impl Shard {
    /// The whole grid as one shard (an unsharded sweep).
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// Whether grid point `index` belongs to this shard.
    pub fn holds(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }

    /// The shard's grid points, in order.
    pub fn indices(&self, grid: usize) -> impl Iterator<Item = usize> {
        (self.k - 1..grid).step_by(self.n)
    }

    /// How many grid points the shard holds.
    pub fn len(&self, grid: usize) -> usize {
        (grid + self.n - self.k) / self.n
    }

    /// Whether the shard holds no point (never, once checked against its grid).
    pub fn is_empty(&self, grid: usize) -> bool {
        self.len(grid) == 0
    }

    /// Its file in the sweep's folder: `shard-K-of-N.csv`.
    pub fn file_name(&self) -> String {
        format!("shard-{}-of-{}.csv", self.k, self.n)
    }

    /// The shard a file name `shard-K-of-N.csv` names (`None` for any other name).
    pub fn from_file_name(name: &str) -> Option<Shard> {
        let (k, n) = name.strip_prefix("shard-")?.strip_suffix(".csv")?.split_once("-of-")?;
        let whole = |s: &str| (!s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())).then(|| s.parse().ok())?;
        Some(Shard {
            k: whole(k)?,
            n: whole(n)?,
        })
    }

    /// Checks `1 ≤ K ≤ N ≤ grid`.
    pub fn check(self, grid: usize) -> Result<Shard, ShardError> {
        let Shard { k, n } = self;
        if k == 0 || k > n {
            return Err(ShardError::KOutOfRange { k, n });
        }
        if n > grid {
            return Err(ShardError::TooManyShards { k, n, grid });
        }
        Ok(self)
    }
}

/// Parses `--shard`: `K/N` or `env/N`.
pub fn parse_shard(text: &str) -> Result<ShardSpec, String> {
    let usage =
        || format!("`{text}`: expected K/N (shard K of N, K from 1) or env/N (K from {SLURM_VAR} or {KUBERNETES_VAR})");
    let (k, n) = text.split_once('/').ok_or_else(usage)?;
    let n: usize = n.trim().parse().map_err(|_| usage())?;
    if n == 0 {
        return Err(format!("`{text}`: N, the number of shards, is at least 1"));
    }
    if k.trim() == "env" {
        return Ok(ShardSpec::Env { n });
    }
    let k: usize = k.trim().parse().map_err(|_| usage())?;
    if k == 0 || k > n {
        return Err(format!("`{text}`: K counts from 1 and is at most N"));
    }
    Ok(ShardSpec::Fixed(Shard { k, n }))
}

impl ShardSpec {
    /// The shard, with `K` read through `var` for `env/N` (see the module
    /// doc), checked against the grid size.
    pub fn resolve(&self, grid: usize, var: &dyn Fn(&str) -> Option<String>) -> Result<Shard, ShardError> {
        let shard = match *self {
            ShardSpec::Fixed(s) => s,
            ShardSpec::Env { n } => {
                let (name, base) = if var(SLURM_VAR).is_some() {
                    (SLURM_VAR, 1)
                } else if var(KUBERNETES_VAR).is_some() {
                    (KUBERNETES_VAR, 0)
                } else {
                    return Err(ShardError::NoVariable { n });
                };
                let text = var(name).unwrap_or_default();
                let value: usize = text.trim().parse().map_err(|_| ShardError::NotANumber {
                    n,
                    var: name,
                    value: text.clone(),
                })?;
                if value < base || value > n - 1 + base {
                    let hint = if base == 1 {
                        format!("submit the array as sbatch --array=1-{n}")
                    } else {
                        format!("the Indexed Job needs completions: {n}")
                    };
                    return Err(ShardError::VariableOutOfRange {
                        n,
                        var: name,
                        value,
                        range: format!("{base} to {}", n - 1 + base),
                        hint,
                    });
                }
                Shard { k: value + 1 - base, n }
            }
        };
        shard.check(grid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_grid() {
        for grid in 1..30 {
            for n in 1..=grid {
                let mut seen = vec![0; grid];
                for k in 1..=n {
                    let s = Shard { k, n };
                    let idx: Vec<usize> = s.indices(grid).collect();
                    assert_eq!(idx.len(), s.len(grid));
                    assert!(!s.is_empty(grid));
                    for i in idx {
                        assert!(s.holds(i));
                        seen[i] += 1;
                    }
                }
                assert!(seen.iter().all(|&c| c == 1), "grid {grid}, {n} shards");
            }
        }
    }

    #[test]
    fn file_names_round_trip() {
        let s = Shard { k: 3, n: 7 };
        assert_eq!(Shard::from_file_name(&s.file_name()), Some(s));
        assert_eq!(Shard::from_file_name("shard-03-of-7.csv"), Some(s));
        for bad in [
            "shard-3-of-7.csv.tmp",
            "shard--of-7.csv",
            "shard-3-of-7 (1).csv",
            "shard-+3-of-7.csv",
        ] {
            assert_eq!(Shard::from_file_name(bad), None, "{bad}");
        }
    }

    #[test]
    fn env_takes_slurm_from_one_and_kubernetes_from_zero() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| pairs.iter().find(|p| p.0 == k).map(|p| p.1.to_string())
        };
        let spec = parse_shard("env/3").unwrap();
        assert_eq!(spec.resolve(10, &env(&[(SLURM_VAR, "3")])), Ok(Shard { k: 3, n: 3 }));
        assert_eq!(
            spec.resolve(10, &env(&[(KUBERNETES_VAR, "0")])),
            Ok(Shard { k: 1, n: 3 })
        );
        assert_eq!(
            spec.resolve(10, &env(&[(KUBERNETES_VAR, "0"), (SLURM_VAR, "2")])),
            Ok(Shard { k: 2, n: 3 })
        );
        let e = spec.resolve(10, &env(&[(SLURM_VAR, "0")])).unwrap_err().to_string();
        assert!(e.contains("SLURM_ARRAY_TASK_ID=0") && e.contains("--array=1-3"), "{e}");
        let e = spec
            .resolve(10, &env(&[(KUBERNETES_VAR, "3")]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("JOB_COMPLETION_INDEX=3") && e.contains("0 to 2"), "{e}");
        let e = spec.resolve(10, &env(&[(SLURM_VAR, "x")])).unwrap_err().to_string();
        assert!(e.contains("SLURM_ARRAY_TASK_ID=\"x\""), "{e}");
        let e = spec.resolve(10, &env(&[])).unwrap_err().to_string();
        assert!(e.contains("neither SLURM_ARRAY_TASK_ID"), "{e}");
        let e = spec.resolve(2, &env(&[(SLURM_VAR, "1")])).unwrap_err().to_string();
        assert!(e.contains("at most 2 shards"), "{e}");
    }

    #[test]
    fn bad_specs_are_refused() {
        for bad in ["", "3", "0/3", "4/3", "1/0", "a/3", "env/", "env/0", "1/-2"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
        assert_eq!(parse_shard("2/5"), Ok(ShardSpec::Fixed(Shard { k: 2, n: 5 })));
    }
}

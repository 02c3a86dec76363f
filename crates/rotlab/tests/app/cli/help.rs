//! `--help`, `--version` and shell completions.

use super::rotlab;

/// `--help` of every subcommand: status 0, on stdout, names the subcommand's flags and shows
/// its example.
#[test]
fn every_subcommand_has_help_with_its_flags_and_an_example() {
    let cases: &[(&[&str], &[&str], &str)] = &[
        (
            &[],
            &[
                "--lesson <NAME>",
                "--theme <THEME>",
                "--version",
                "render",
                "convert",
                "slerp",
                "quat",
                "completions",
            ],
            "rotlab render --lesson slerp --out slerp.png",
        ),
        (
            &["render"],
            &[
                "--lesson <NAME>",
                "--size <WxH>",
                "--theme <THEME>",
                "--out <FILE.png>",
                "gimbal-lock",
            ],
            "rotlab render --lesson gimbal-lock --out gimbal.png",
        ),
        (
            &["convert"],
            &[
                "--euler <ORDER:A,B,C>",
                "--quat <W,X,Y,Z>",
                "--axis-angle <X,Y,Z:ANGLE>",
                "--matrix <M00,...,M22>",
                "--to-order <ORDER>",
                "--extrinsic",
                "--radians",
                "--json",
            ],
            "rotlab convert --euler ZYX:30,45,60 --json",
        ),
        (
            &["slerp"],
            &[
                "--from <W,X,Y,Z>",
                "--to <W,X,Y,Z>",
                "--t <T>",
                "--long",
                "--json",
            ],
            "rotlab slerp --from 1,0,0,0 --to 0,0,0,1 --t 0.5 --json",
        ),
        (
            &["quat"],
            &["mul", "conj", "inv", "norm", "--json"],
            "rotlab quat mul 0,1,0,0 0,0,1,0 --json",
        ),
        (
            &["quat", "mul"],
            &["<P>", "<Q>", "--json"],
            "rotlab quat mul 0,1,0,0 0,0,1,0",
        ),
        (
            &["quat", "conj"],
            &["<P>", "--json"],
            "rotlab quat conj 1,2,3,4 --json",
        ),
        (
            &["quat", "inv"],
            &["<P>", "--json"],
            "rotlab quat inv -1,2,-3,4",
        ),
        (
            &["quat", "norm"],
            &["<P>", "--json"],
            "rotlab quat norm 3,4,0,0",
        ),
        (
            &["completions"],
            &["<SHELL>", "bash", "zsh", "fish"],
            "rotlab completions bash >",
        ),
    ];
    for (sub, flags, example) in cases {
        for help in ["--help", "-h"] {
            let mut args = sub.to_vec();
            args.push(help);
            let o = rotlab(&args);
            assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
            assert!(o.stderr.is_empty(), "{args:?}: {}", o.stderr);
            let usage = format!("Usage: rotlab {}", sub.join(" "));
            assert!(
                o.stdout.contains(usage.trim_end()),
                "{args:?}: {}",
                o.stdout
            );
            for flag in *flags {
                assert!(
                    o.stdout.contains(flag),
                    "{args:?}: no {flag} in {}",
                    o.stdout
                );
            }
            assert!(o.stdout.contains("Example"), "{args:?}: {}", o.stdout);
            assert!(
                o.stdout.contains(example),
                "{args:?}: no '{example}' in {}",
                o.stdout
            );
        }
    }
    // `rotlab help SUB` is the same page as `rotlab SUB --help`
    assert_eq!(
        rotlab(&["help", "convert"]).stdout,
        rotlab(&["convert", "--help"]).stdout
    );
}

#[test]
fn version_prints_the_crate_version() {
    for flag in ["--version", "-V"] {
        let o = rotlab(&[flag]);
        assert_eq!(o.code, 0, "{}", o.stderr);
        assert_eq!(
            o.stdout,
            format!("rotlab {}\n", env!("CARGO_PKG_VERSION")),
            "{flag}"
        );
    }
}

#[test]
fn completions_for_bash_zsh_and_fish() {
    for shell in ["bash", "zsh", "fish"] {
        let o = rotlab(&["completions", shell]);
        assert_eq!(o.code, 0, "{shell}: {}", o.stderr);
        assert!(o.stdout.len() > 500, "{shell}: {}", o.stdout);
        for word in ["rotlab", "convert", "render", "axis-angle"] {
            assert!(o.stdout.contains(word), "{shell}: no {word}");
        }
    }
    let bash = rotlab(&["completions", "bash"]).stdout;
    assert!(
        bash.contains("complete -F _rotlab"),
        "a bash completion: {bash}"
    );
    let zsh = rotlab(&["completions", "zsh"]).stdout;
    assert!(zsh.starts_with("#compdef rotlab"), "a zsh completion");
    let fish = rotlab(&["completions", "fish"]).stdout;
    assert!(fish.contains("complete -c rotlab"), "a fish completion");
}

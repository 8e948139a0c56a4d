//! `oxvdb dump`: the canonical text form of a file's grids ([`oxvdb::io::dump`]).

use oxvdb::io::{VdbReader, dump};

/// Arguments of `oxvdb dump`.
#[derive(clap::Args, Debug)]
pub struct DumpArgs {
    /// The .vdb file.
    pub file: std::path::PathBuf,
}

/// Runs `oxvdb dump`.
pub(crate) fn run(args: &DumpArgs) -> super::CliResult {
    let mut reader =
        VdbReader::open(&args.file).map_err(|e| format!("{}: {e}", args.file.display()))?;
    let text = dump(&mut reader).map_err(|e| format!("{}: {e}", args.file.display()))?;
    super::emit(&text)
}

//! `report`: renders the analysis of a scenario as SVG figures, an HTML page and results.json.
//! See `report --help`.

use std::process::ExitCode;

fn main() -> ExitCode {
    match truckride_reports::cli::run(std::env::args().skip(1)) {
        Ok(outcome) => {
            println!("{outcome}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("report: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

fn main() -> std::process::ExitCode {
    knitc::cli::main()
}

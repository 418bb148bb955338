// Exit codes of all three executables (documented in README and docs/cli.md).
#pragma once

namespace cp::cli {

enum ExitCode : int { kOk = 0, kRuntimeFailure = 1, kBadInput = 2, kInterrupted = 130 };

}  // namespace cp::cli

// `chromaplan` CLI entry point: dispatches to registered subcommands.
#include <iostream>

#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace cp::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

Registrar::Registrar(std::string name, std::string summary, CommandFn fn) {
  registry()[name] = Command{name, std::move(summary), std::move(fn)};
}

}  // namespace cp::cli

namespace {
void printUsage() {
  std::cout << "usage: chromaplan <command> [options]\n\ncommands:\n";
  for (const auto& [name, cmd] : cp::cli::registry()) {
    std::cout << "  " << name;
    for (size_t i = name.size(); i < 14; ++i) std::cout << ' ';
    std::cout << cmd.summary << "\n";
  }
  std::cout << "\nRun `chromaplan <command> --help` for a command's options.\n"
               "Exit codes: 0 ok, 1 runtime failure, 2 bad input or usage, 130 interrupted.\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage();
    return args.empty() ? cp::cli::kBadInput : cp::cli::kOk;
  }
  auto& reg = cp::cli::registry();
  auto it = reg.find(args[0]);
  if (it == reg.end()) {
    std::cerr << "chromaplan: unknown command '" << args[0] << "' (see chromaplan --help)\n";
    return cp::cli::kBadInput;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    return it->second.run(rest);
  } catch (const cp::cli::UsageError& e) {
    std::cerr << "chromaplan " << args[0] << ": " << e.what() << " (see --help)\n";
    return cp::cli::kBadInput;
  } catch (const cp::InputError& e) {
    std::cerr << "chromaplan " << args[0] << ": error: " << e.what() << "\n";
    return cp::cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "chromaplan " << args[0] << ": failed: " << e.what() << "\n";
    return cp::cli::kRuntimeFailure;
  }
}

// Subcommand registry for the `chromaplan` CLI. Each subcommand lives in its own
// app/cli/<name>.cpp and registers itself with CHROMAPLAN_COMMAND, so adding a
// command never touches main.cpp.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/exit_codes.hpp"

namespace cp::cli {

using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string name;
  std::string summary;  // one line shown by `chromaplan --help`
  CommandFn run;
};

std::map<std::string, Command>& registry();

struct Registrar {
  Registrar(std::string name, std::string summary, CommandFn fn);
};

}  // namespace cp::cli

#define CHROMAPLAN_CONCAT_INNER(a, b) a##b
#define CHROMAPLAN_CONCAT(a, b) CHROMAPLAN_CONCAT_INNER(a, b)
#define CHROMAPLAN_COMMAND(name, summary, fn) \
  static const ::cp::cli::Registrar CHROMAPLAN_CONCAT(chromaplan_registrar_, __LINE__)(name, summary, fn)

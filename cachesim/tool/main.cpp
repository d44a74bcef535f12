// cachesim: the command line. `run` simulates caches on traces, `convert`
// rewrites a trace in another format, and a Dinero IV command line
// (-l1-usize ... -informat d < trace) runs one Dinero-style cache.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cachesim/trace.h"
#include "options.h"
#include "report.h"
#include "run.h"

namespace {

using namespace cachesim;
using namespace cachesim::tool;

const std::map<std::string, TraceFormat> kFormats = {
    {"din", TraceFormat::din},
    {"dinero-d", TraceFormat::dinero_din},
    {"dinero-D", TraceFormat::dinero_ext},
    {"binary", TraceFormat::binary},
};

// Writes `text` to PATH.tmp.<pid> and renames it over PATH ("-": stdout).
void write_atomically(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    return;
  }
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error(temp + ": cannot create: " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) {
    std::remove(temp.c_str());
    throw std::runtime_error(temp + ": write error");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp.c_str());
    throw std::runtime_error(path + ": cannot rename " + temp + " over it: " + why);
  }
}

int run_dinero(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "-help" || args[0] == "--help")) {
    std::cout << "Usage: cachesim [Dinero IV flags] < TRACE\n"
                 "Simulates one level-1 unified cache as Dinero IV does; the supported flags:\n"
              << dinero_help() << "Other commands: cachesim run --help, cachesim convert --help\n";
    return 0;
  }
  const RunOptions options = parse_dinero_command_line(args);
  const System system = run(options, nullptr);
  print_text(std::cout, system, options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (is_dinero_command_line(args) || (args.size() == 1 && args[0] == "-help")) return run_dinero(args);

    CLI::App app{"cachesim: trace-driven cache simulator (docs/CACHESIM.md). A Dinero IV command line\n"
                 "(cachesim -l1-usize 32k -l1-ubsize 32 ... < trace) runs one Dinero-style cache; cachesim -help lists its flags."};
    app.require_subcommand(1);

    CLI::App* run_cmd = app.add_subcommand("run", "simulate one or more caches on traces, in one pass");
    std::vector<std::string> specs, inputs;
    std::string format, json_path;
    RunOptions options;
    bool quiet = false;
    run_cmd->add_option("--cache", specs,
                        "NAME:size=32k,line=32,assoc=4|full,repl=lru|fifo|random,seed=N,write=back|through,\n"
                        "alloc=always|never|nofetch,range=LO-HI (hex, inclusive; repeatable),stream=N,off  (repeatable)")
        ->required()
        ->allow_extra_args(false);
    run_cmd->add_option("inputs", inputs, "[NAME=]TRACE ...: NAME= feeds the whole trace to cache NAME; - is standard input")
        ->required();
    run_cmd->add_option("--format", format, "din | dinero-d | dinero-D | binary (default: detected per input)")
        ->check(CLI::IsMember({"din", "dinero-d", "dinero-D", "binary"}));
    run_cmd->add_option("--json", json_path, "also write the JSON report to FILE (- = standard output, instead of the text)");
    run_cmd->add_option("--skipcount", options.skipcount, "skip the first N records");
    run_cmd->add_option("--maxcount", options.maxcount, "stop after N records");
    run_cmd->add_option("--flushcount", options.flushcount, "copy back and invalidate every cache every N records");
    run_cmd->add_flag("--quiet", quiet, "no progress lines on stderr");

    CLI::App* convert_cmd = app.add_subcommand("convert", "rewrite a trace in another format (din <-> binary)");
    std::string in_path, out_path, from, to;
    unsigned stream = 0;
    convert_cmd->add_option("input", in_path, "trace to read (- = standard input)")->required();
    convert_cmd->add_option("output", out_path, "trace to write, atomically (- = standard output)")->required();
    convert_cmd->add_option("--from", from, "input format (default: detected)")->check(CLI::IsMember({"din", "dinero-d", "dinero-D", "binary"}));
    convert_cmd->add_option("--to", to, "output format: din | dinero-D | binary (default: binary for a text input, din for binary)")
        ->check(CLI::IsMember({"din", "dinero-D", "binary"}));
    convert_cmd->add_option("--stream", stream, "tag every record with this stream (1..255; binary output only)")->check(CLI::Range(1, 255));

    CLI11_PARSE(app, argc, argv);

    if (run_cmd->parsed()) {
      for (const std::string& s : specs) options.caches.push_back(parse_cache_spec(s));
      for (const std::string& i : inputs) options.inputs.push_back(parse_input(i, options.caches));
      if (!format.empty()) options.format = kFormats.at(format);
      const System system = run(options, quiet ? nullptr : &std::cerr);
      if (json_path != "-") print_text(std::cout, system, options);
      if (!json_path.empty()) write_atomically(json_path, json_report(system, options));
      return 0;
    }

    const auto reader = from.empty() ? TraceReader::open(in_path) : TraceReader::open(in_path, kFormats.at(from));
    const TraceFormat out_format = !to.empty() ? kFormats.at(to)
                                   : reader->format() == TraceFormat::binary ? TraceFormat::din
                                                                              : TraceFormat::binary;
    if (stream != 0 && out_format != TraceFormat::binary) throw std::invalid_argument("--stream needs binary output (din has no stream field)");
    TraceWriter writer(out_path, out_format);
    std::vector<Ref> batch(size_t{1} << 14);
    while (const size_t n = reader->read(batch)) {
      if (stream != 0)
        for (size_t i = 0; i < n; ++i) batch[i].stream = static_cast<uint8_t>(stream);
      writer.write(std::span<const Ref>(batch.data(), n));
    }
    writer.commit();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "cachesim: " << e.what() << "\n";
    return 1;
  }
}

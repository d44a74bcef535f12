// emdavid-board: the emulated board as a separate process, serving the wire
// protocol (docs/WIRE.md) on a Unix or TCP loopback socket, so the whole GLES
// stack can run against it in another process (EMDAVID_BACKEND=socket:...).
// Usage and options: --help, docs/BOARD.md.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "dispatcher.h"
#include "faults.h"
#include "flash_service.h"
#include "host_emu/board.h"
#include "host_emu/board_options.h"
#include "host_emu/flash.h"
#include "hw_regs/board_regs.h"
#include "listener.h"
#include "server.h"

namespace {

constexpr const char* kFaultHelp =
    "Fault injection (--faults 'RULE;RULE...', docs/BOARD.md):\n"
    "  RULE := KIND[@COND,COND...]\n"
    "  KIND := drop | drop_request | corrupt | duplicate | delay | disconnect | bus_error | device_error\n"
    "  COND := op=TYPE (read32, write32, write_batch, burst_write, burst_read, wait_irq, hello, reset, flash_*)\n"
    "        | at=N (the Nth matching request) | every=N | p=F (seeded by --seed) | count=N\n"
    "        | ms=N (delay) | bytes=N (disconnect) | bit=N (corrupt)\n"
    "  device_error counts doorbell writes: at=2 damages the header of the 2nd VB rung.\n"
    "  e.g. --faults 'drop@op=burst_write,at=3;corrupt@op=read32,every=50' --seed 7\n";

// "SECTOR_BYTES:SECTOR_COUNT"; empty: the defaults.
host_emu::FlashParams parse_flash_geometry(const std::string& text) {
  host_emu::FlashParams p;
  if (text.empty()) return p;
  unsigned long long bytes = 0, count = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%llu:%llu%c", &bytes, &count, &tail) != 2 || bytes > UINT32_MAX || count > UINT32_MAX)
    throw std::invalid_argument("--flash-geometry " + text + ": expected SECTOR_BYTES:SECTOR_COUNT");
  p.sector_bytes = static_cast<uint32_t>(bytes);
  p.sector_count = static_cast<uint32_t>(count);
  if (const std::string why = host_emu::check(p); !why.empty())
    throw std::invalid_argument("--flash-geometry " + text + ": " + why);
  return p;
}

// "OPS[:BYTES]".
host_emu::PowerBudget parse_power_cut(const std::string& text) {
  unsigned long long ops = 0, bytes = UINT64_MAX;
  char tail = 0;
  const int n = std::sscanf(text.c_str(), "%llu:%llu%c", &ops, &bytes, &tail);
  if ((n != 1 && n != 2) || ops > UINT32_MAX || text.find_first_not_of("0123456789:") != std::string::npos)
    throw std::invalid_argument("--flash-power-cut " + text + ": expected OPS[:BYTES]");
  return {static_cast<uint32_t>(ops), bytes};
}

// The slot the boot loader selected at start-up; "slot": null when none.
nlohmann::json boot_json(const host_emu::BootStatus& boot) {
  nlohmann::json j = {{"slot", nullptr}, {"text", host_emu::describe_boot(boot)}};
  if (boot.boot_slot == host_emu::kNoSlot) return j;
  const host_emu::SlotStatus& s = boot.slots[boot.boot_slot];
  j["slot"] = boot.boot_slot;
  j["image_version"] = s.header.version;
  j["build_info"] = s.header.build_info;
  j["board_id"] = s.header.board_id;
  j["image_bytes"] = s.header.image_bytes();
  j["image_crc"] = s.image_crc;
  j["generation"] = s.boot_seq;
  return j;
}

// The counters and the boot slot as JSON, written to a temporary name and renamed.
void write_stats_json(const std::string& path, const board_server::ServerStats& st, uint64_t doorbells,
                      const host_emu::BootStatus& booted) {
  const board_server::SessionStats& s = st.traffic;
  nlohmann::json by_type = nlohmann::json::object();
  for (int t = 0; t < 256; ++t)
    if (s.by_type[t]) by_type[wire::is_known_type(static_cast<uint8_t>(t)) ? wire::to_string(static_cast<wire::Type>(t))
                                                                          : std::to_string(t)] = s.by_type[t];
  const nlohmann::json j = {{"clients", st.clients},   {"rejected", st.rejected},   {"requests", s.requests},
                            {"executed", s.executed},  {"replayed", s.replayed},    {"refused", s.refused},
                            {"faults", s.faults},      {"skipped_bytes", s.skipped_bytes},
                            {"bytes_in", s.bytes_in},  {"bytes_out", s.bytes_out},  {"doorbells", doorbells},
                            {"requests_by_type", by_type}, {"boot", boot_json(booted)}};
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error("--stats-json " + path + ": cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("--stats-json " + path + ": cannot rename " + tmp + ": " + std::strerror(errno));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "emdavid-board: the emulated emDavid board (host_emu::Board with all its devices) serving the "
      "host<->board wire protocol on a socket, one client at a time. Run the stack against it with "
      "EMDAVID_BACKEND=socket:PATH (or socket:tcp:127.0.0.1:PORT)."};
  std::string listen, board_options, faults_spec, flash_file, flash_geometry, flash_power_cut, stats_json;
  std::string serial = "EMU-0001";
  uint64_t seed = 1;
  int ready_fd = -1;
  bool verbose = false;
  app.add_option("--listen", listen,
                 "where to listen: /path.sock (unix:/path.sock) or tcp:127.0.0.1:PORT (port 0: the kernel picks "
                 "one; the 'listening on' line names it)")
      ->required();
  app.add_option("--board", board_options, "board options, as after 'inproc:' in EMDAVID_BACKEND, e.g. gmem=32M,display=DIR");
  app.add_option("--flash", flash_file,
                 "file backing the board's NOR flash (created erased and formatted when missing); without it the "
                 "flash lives in memory, erased with its slot table (docs/FLASH.md)");
  app.add_option("--flash-geometry", flash_geometry,
                 "SECTOR_BYTES:SECTOR_COUNT of the emulated flash (default 65536:64)");
  app.add_option("--flash-power-cut", flash_power_cut,
                 "OPS[:BYTES]: the flash loses power after OPS erase/program operations (or BYTES bytes): a "
                 "simulated power loss; the board keeps serving, later flash requests fail with power_lost");
  app.add_option("--stats-json", stats_json,
                 "at exit, write the traffic counters (per request type, bytes each way) and the flash slot booted "
                 "at start-up as JSON to this file");
  app.add_option("--faults", faults_spec, "fault-injection rules (grammar below)");
  app.add_option("--seed", seed, "seed of the p= fault draws and of corrupt's bit choice")->default_val(1);
  app.add_option("--ready-fd", ready_fd,
                 "also write the 'listening on ADDR' line to this inherited descriptor and close it (start-up "
                 "handshake for tests and scripts)");
  app.add_option("--serial", serial, "serial number the board reports in HELLO")->default_val(serial);
  app.add_flag("--verbose,-v", verbose, "log every request (stderr)");
  char options_help[1024];
  host_emu::describe_board_options(options_help, sizeof options_help);
  app.footer(std::string("Board options (--board):\n") + options_help + "\n" + kFaultHelp +
             "\nThe board prints 'listening on ADDR' on stdout once it accepts clients, logs connections and "
             "faults on stderr, and exits 0 on SIGTERM/SIGINT after closing the client and removing its socket.");
  CLI11_PARSE(app, argc, argv);

  try {
    // A file-size limit (ulimit -f) on the --flash file must fail that write
    // with EFBIG, reported as a flash I/O error, not kill the board.
    std::signal(SIGXFSZ, SIG_IGN);
    host_emu::BoardParams params;
    char err[256];
    if (!host_emu::apply_board_options(board_options.c_str(), &params, "--board", err, sizeof err))
      throw std::invalid_argument(err);
    if (const std::string why = host_emu::check(params); !why.empty())
      throw std::invalid_argument("--board " + board_options + ": " + why);
    board_server::FaultPlan faults(faults_spec, seed, board_server::wire_type_from_name);

    host_emu::Board board(params);
    const host_emu::FlashParams flash_params = parse_flash_geometry(flash_geometry);
    host_emu::Flash flash =
        flash_file.empty() ? host_emu::Flash::formatted(flash_params) : host_emu::Flash::open_file(flash_file, flash_params);
    if (!flash_power_cut.empty()) flash.set_power_budget(parse_power_cut(flash_power_cut));
    uint32_t board_id = 0;
    board.read32(hw::board::map::kBoardBase + hw::board::BOARD_ID::kOffset, &board_id);
    board_server::FlashService flash_service(flash, board_id);
    const host_emu::BootStatus booted = flash_service.boot();
    std::fprintf(stderr, "emdavid-board: boot: %s (flash %s)\n", host_emu::describe_boot(booted).c_str(),
                 flash_file.empty() ? "in memory" : flash_file.c_str());
    board_server::Listener listener(board_server::parse_listen_address(listen));
    board_server::Server* server_ptr = nullptr;
    board_server::Dispatcher dispatcher(board, &flash_service, faults, {serial, "emdavid-board (host_emu)"},
                                        [&](uint32_t us) { return server_ptr->pause_us(us); });
    board_server::Server server(listener, dispatcher, faults, verbose);
    server_ptr = &server;

    const std::string ready = "listening on " + listener.bound() + "\n";
    std::fputs(ready.c_str(), stdout);
    std::fflush(stdout);
    if (ready_fd >= 0) {
      if (write(ready_fd, ready.data(), ready.size()) != static_cast<ssize_t>(ready.size()))
        std::fprintf(stderr, "emdavid-board: --ready-fd %d: cannot write the ready line\n", ready_fd);
      close(ready_fd);
    }
    std::fprintf(stderr, "emdavid-board: serving %s (gmem %u bytes%s%s)\n", listener.bound().c_str(),
                 params.gmem_bytes, params.display_dir.empty() ? "" : ", display ",
                 params.display_dir.c_str());
    if (!faults.empty()) std::fprintf(stderr, "emdavid-board: faults '%s', seed %llu\n", faults_spec.c_str(),
                                      static_cast<unsigned long long>(seed));

    server.run();
    const board_server::ServerStats& st = server.stats();
    const board_server::SessionStats& s = st.traffic;
    std::fprintf(stderr,
                 "emdavid-board: served %llu clients (%llu turned away): %llu requests, %llu executed, %llu "
                 "answered from the reply cache, %llu refused; %llu bytes in, %llu out; %llu doorbells\n",
                 static_cast<unsigned long long>(st.clients), static_cast<unsigned long long>(st.rejected),
                 static_cast<unsigned long long>(s.requests), static_cast<unsigned long long>(s.executed),
                 static_cast<unsigned long long>(s.replayed), static_cast<unsigned long long>(s.refused),
                 static_cast<unsigned long long>(s.bytes_in), static_cast<unsigned long long>(s.bytes_out),
                 static_cast<unsigned long long>(dispatcher.doorbells()));
    if (!faults.empty()) std::fprintf(stderr, "emdavid-board: faults:\n%s", faults.summary().c_str());
    if (!stats_json.empty()) write_stats_json(stats_json, st, dispatcher.doorbells(), booted);
    std::fprintf(stderr, "emdavid-board: closing %s and exiting\n", listener.bound().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "emdavid-board: %s\n", e.what());
    return 1;
  }
}

// emdavid-flash: puts a bitstream/firmware image on a board's flash (the
// update sequence of update.h), shows what the flash holds, lists boards, and
// builds images from a payload. The board is any remote back-end spec
// (usb:..., socket:...), as EMDAVID_BACKEND takes it.
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hw_regs/board_regs.h"
#include "links/open.h"
#include "links/usb.h"
#include "update.h"

namespace {

struct Failure {
  std::string what;
};

std::vector<uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Failure{fmt::format("{}: cannot open: {}", path, std::strerror(errno))};
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Failure{fmt::format("{}: read failed", path)};
  return bytes;
}

// Temp file in the same directory, then rename: a reader never sees half an image.
void write_file_atomic(const std::string& path, const std::vector<uint8_t>& bytes) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Failure{fmt::format("{}: cannot create: {}", tmp, std::strerror(errno))};
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) break;
    done += static_cast<size_t>(w);
  }
  const bool ok = done == bytes.size() && ::fsync(fd) == 0;
  const std::string why = std::strerror(errno);
  ::close(fd);
  if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = ok ? std::strerror(errno) : why;
    ::unlink(tmp.c_str());
    throw Failure{fmt::format("{}: cannot write: {}", path, reason)};
  }
}

// "EMULATED", "fpga_i", ... (BOARD_ID.KIND names, code 0xB0A2), or the whole word "0xB0A20001".
uint32_t parse_board_id(const std::string& text) {
  namespace b = hw::board;
  for (uint32_t k = 0; k < b::kBoardKindCount; ++k) {
    const std::string kind = b::to_string(static_cast<b::BoardKind>(k));
    if (strcasecmp(kind.c_str(), text.c_str()) == 0)
      return b::BOARD_ID::CODE.put(b::kDeviceId) | b::BOARD_ID::KIND.put(static_cast<b::BoardKind>(k));
  }
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0' || errno != 0 || v > 0xFFFFFFFFul)
    throw Failure{fmt::format("--board-id {}: not a board kind (EMULATED, FPGA_I, FPGA_II) or a 32-bit BOARD_ID word",
                              text)};
  return static_cast<uint32_t>(v);
}

using LinkPtr = std::unique_ptr<links::RemoteLink>;

// How messages name the board: `board "usb:"`.
std::string board_name(const std::string& spec) { return fmt::format("board \"{}\"", spec); }

LinkPtr open_board(const std::string& spec) {
  char err[512] = {};
  links::RemoteLink* link = links::open_remote_link(spec.c_str(), err, sizeof err);
  if (!link) throw Failure{fmt::format("{}: {}", board_name(spec), err)};
  return LinkPtr(link);
}

// One line per quarter of each phase, or a live line on a terminal.
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(STDERR_FILENO) == 1) {}
  void operator()(const char* phase, uint64_t done, uint64_t total) {
    const unsigned pct = total ? static_cast<unsigned>(done * 100 / total) : 100;
    if (tty_) {
      std::fprintf(stderr, "\remdavid-flash: %-6s %3u%% (%llu / %llu bytes)%s", phase, pct,
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                   done == total ? "\n" : "");
      return;
    }
    if (phase != phase_) {
      phase_ = phase;
      next_pct_ = 25;
    }
    if (pct >= next_pct_ || done == total) {
      std::fprintf(stderr, "emdavid-flash: %s %u%% (%llu / %llu bytes)\n", phase, pct,
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
      next_pct_ = (pct / 25 + 1) * 25;
    }
  }

 private:
  bool tty_;
  const char* phase_ = nullptr;
  unsigned next_pct_ = 25;
};

int do_flash(const std::string& spec, const std::string& image_path) {
  const std::vector<uint8_t> image = read_file(image_path);
  LinkPtr link = open_board(spec);
  ProgressPrinter printer;
  const emdavid_flash::UpdateResult r =
      emdavid_flash::update(*link, image_path, image, [&](const char* p, uint64_t d, uint64_t t) { printer(p, d, t); });
  if (!r.ok) throw Failure{fmt::format("{}: {}", board_name(spec), r.error)};
  if (r.unchanged)
    std::printf("%s: slot %u already boots this image (generation %u); nothing written\n", spec.c_str(), r.slot,
                r.generation);
  else
    std::printf("%s: %s written to slot %u, verified and activated (generation %u)\n", spec.c_str(),
                image_path.c_str(), r.slot, r.generation);
  return 0;
}

int do_info(const std::string& spec) {
  LinkPtr link = open_board(spec);
  const links::BoardInfo& b = link->board_info();
  links::FlashInfo f;
  if (link->flash_info(&f) != ddi::Status::ok) throw Failure{fmt::format("{}: {}", board_name(spec), link->last_error())};
  std::printf("board %s: %s, serial %.32s, firmware %.32s\n", spec.c_str(),
              emdavid_flash::describe_board_id(b.board_id).c_str(), b.serial, b.firmware);
  std::printf("flash: %u bytes, sectors of %u bytes, %u slots\n", f.flash_bytes, f.sector_bytes, f.slot_count);
  for (uint32_t i = 0; i < f.slot_count; ++i) {
    const wire::SlotInfo& s = f.slots[i];
    std::printf("slot %u: offset 0x%08X, %u bytes: ", i, s.offset, s.bytes);
    uint8_t header[host_emu::kImageHeaderBytes];
    host_emu::ImageHeader h;
    if (!s.valid) {
      const bool read = link->flash_read(s.offset, header, sizeof header) == ddi::Status::ok;
      const bool erased = read && std::all_of(header, header + sizeof header, [](uint8_t v) { return v == 0xFF; });
      std::printf("%s\n", erased ? "empty" : "no valid image");
      continue;
    }
    if (link->flash_read(s.offset, header, sizeof header) != ddi::Status::ok ||
        host_emu::parse_image(header, sizeof header, &h, true) != host_emu::ImageError::none)
      throw Failure{fmt::format("{}: slot {} header: {}", board_name(spec), i, link->last_error())};
    std::printf("%s: image version %u \"%s\", %u bytes, CRC-32 0x%08X, generation %u\n",
                s.boot ? "BOOTS" : (s.generation ? "bootable" : "written, not activated"), h.version,
                h.build_info.c_str(), s.image_bytes, s.image_crc, s.generation);
  }
  return 0;
}

// The USB boards a `--board usb:serial=...` can name; none attached is an error.
int do_list() {
  namespace usb = links::usb;
  char err[512] = {};
  std::unique_ptr<usb::UsbBus, void (*)(usb::UsbBus*)> bus(usb::open_libusb_bus(err, sizeof err),
                                                            usb::close_libusb_bus);
  if (!bus) throw Failure{fmt::format("usb: {}", err)};
  constexpr int kMaxBoards = 32;
  usb::UsbBoardId ids[kMaxBoards];
  const usb::UsbSpec spec;  // the default VID:PID
  const int count = bus->list(spec.vid, spec.pid, ids, kMaxBoards, err, sizeof err);
  if (count < 0) throw Failure{fmt::format("usb: {}", err)};
  if (count == 0) {
    usb::select_board(ids, 0, spec, err, sizeof err);  // its words for "none attached"
    throw Failure{fmt::format("usb: {}", err)};
  }
  for (int i = 0; i < std::min(count, kMaxBoards); ++i) {
    char path[32];
    usb::format_port_path(ids[i], path, sizeof path);
    std::printf("usb:serial=%s  (bus %u port %s, %04x:%04x)\n", ids[i].serial[0] ? ids[i].serial : "?", ids[i].bus,
                path, ids[i].vid, ids[i].pid);
  }
  if (count > kMaxBoards)
    std::fprintf(stderr, "emdavid-flash: %d boards attached, the first %d listed\n", count, kMaxBoards);
  return 0;
}

int do_make_image(const std::string& payload_path, const std::string& board_id_text, uint32_t version,
                  const std::string& build_info, const std::string& out) {
  const uint32_t board_id = parse_board_id(board_id_text);
  if (build_info.size() > host_emu::kBuildInfoMaxBytes)
    throw Failure{fmt::format("--build-info '{}' is {} bytes; the image header holds at most {}", build_info,
                              build_info.size(), host_emu::kBuildInfoMaxBytes)};
  const std::vector<uint8_t> payload = read_file(payload_path);
  if (payload.size() > UINT32_MAX - host_emu::kImageHeaderBytes)
    throw Failure{fmt::format("{}: payload of {} bytes is too large for an image", payload_path, payload.size())};
  const std::vector<uint8_t> image = host_emu::make_image(board_id, version, build_info, payload.data(),
                                                          static_cast<uint32_t>(payload.size()));
  write_file_atomic(out, image);
  std::printf("%s: image version %u for board %s, %zu bytes (payload %zu bytes)\n", out.c_str(), version,
              emdavid_flash::describe_board_id(board_id).c_str(), image.size(), payload.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "emdavid-flash: write a bitstream/firmware image to a board's flash.\n"
      "  emdavid-flash IMAGE [--board SPEC]   erase the slot the board does not boot, write IMAGE in chunks,\n"
      "                                       read it back, and activate it only when it verified\n"
      "  emdavid-flash --info [--board SPEC]  the flash and what each slot holds\n"
      "  emdavid-flash --list                 boards attached over USB\n"
      "  emdavid-flash --make-image PAYLOAD --board-id KIND -o IMAGE [--image-version N] [--build-info TEXT]\n"
      "A refused image (corrupt, built for another board, too large) is never written; the board keeps\n"
      "booting its previous image until the new one is verified (docs/FLASH.md)."};
  std::string image, spec = "usb:", payload, board_id, out, build_info;
  uint32_t version = 1;
  bool info = false, list = false;
  app.add_option("IMAGE", image, "image file (from --make-image) to flash");
  app.add_option("--board", spec, "the board: usb:[vid=,pid=,serial=] or socket:PATH / socket:tcp:HOST:PORT")
      ->capture_default_str();
  app.add_flag("--info", info, "print the board's flash geometry and slots");
  app.add_flag("--list", list, "list the boards attached over USB");
  auto* make = app.add_option("--make-image", payload, "build an image from this payload file (with -o, --board-id)");
  app.add_option("--board-id", board_id, "board the image is for: EMULATED, FPGA_I, FPGA_II or a BOARD_ID word");
  app.add_option("-o,--output", out, "image file to write (--make-image)");
  app.add_option("--image-version", version, "image version recorded in the header (--make-image)")
      ->capture_default_str();
  app.add_option("--build-info", build_info,
                 fmt::format("text recorded in the header, at most {} bytes (--make-image)", host_emu::kBuildInfoMaxBytes));
  CLI11_PARSE(app, argc, argv);

  try {
    const int modes = !image.empty() + info + list + (make->count() > 0);
    if (modes != 1) throw Failure{"give exactly one of IMAGE, --info, --list, --make-image (see --help)"};
    if (make->count()) {
      if (board_id.empty() || out.empty()) throw Failure{"--make-image needs --board-id and -o IMAGE"};
      return do_make_image(payload, board_id, version, build_info, out);
    }
    if (list) return do_list();
    if (info) return do_info(spec);
    return do_flash(spec, image);
  } catch (const Failure& f) {
    std::fprintf(stderr, "emdavid-flash: %s\n", f.what.c_str());
    return 1;
  }
}

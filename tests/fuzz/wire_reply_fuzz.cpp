// libFuzzer target, host side: input bytes are what a board sent back. They
// go (1) through FrameReader and every reply decoder, and (2) into a real
// links::RemoteLink as its transport's received bytes while it opens and
// runs one of each operation (WAIT_IDLE, SUBMIT_VB and READ_MULTI too) (the transport reports the link down when the
// input is used up, so nothing waits). Nothing may crash, read past a
// buffer or return data from a reply that did not check. Run as it is and
// with CRCs recomputed.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "links/remote_link.h"
#include "links/transport.h"
#include "wire/frame.h"
#include "wire/packets.h"
#include "wire_fuzz_common.h"

namespace {

template <class Reply>
bool decode_as(const wire::Frame& f) {
  Reply r;
  wire::Fault why;
  return wire::decode(f, &r, &why);
}

template <class... Reply>
void decode_all(const wire::Frame& f) {
  (decode_as<Reply>(f), ...);
}

void decode_stream(const uint8_t* data, size_t size) {
  static wire::FrameReader reader;
  char line[512];
  wire_fuzz::for_each_frame(reader, data, size, [&](const wire::Frame& f) {
    wire::format_frame(f, line, sizeof line);
    decode_all<wire::HelloReply, wire::Read32Reply, wire::Write32Reply, wire::WriteBatchReply, wire::BurstWriteReply,
               wire::BurstReadReply, wire::WaitIrqReply, wire::ResetReply, wire::FlashInfoReply,
               wire::FlashEraseReply, wire::FlashWriteReply, wire::FlashReadReply, wire::FlashActivateReply,
               wire::WaitIdleReply, wire::SubmitVbReply, wire::ReadMultiReply, wire::ErrorReply>(f);
  });
}

// The board's side of the pipe is the fuzz input, handed out in uneven pieces.
class InputTransport final : public links::Transport {
 public:
  InputTransport(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  ddi::Status send(const uint8_t*, uint32_t) override { return ddi::Status::ok; }
  ddi::Status receive(uint8_t* buf, uint32_t room, uint32_t* got, uint32_t) override {
    *got = 0;
    if (at_ == size_) return ddi::Status::link_down;
    size_t n = size_ - at_ < piece_ ? size_ - at_ : piece_;
    if (n > room) n = room;
    std::memcpy(buf, data_ + at_, n);
    at_ += n;
    *got = static_cast<uint32_t>(n);
    piece_ = piece_ * 5 % 4093 + 1;
    return ddi::Status::ok;
  }
  const char* last_error() const override { return "fuzz input used up"; }
  const char* name() const override { return "fuzz"; }

 private:
  const uint8_t* data_;
  size_t size_, at_ = 0, piece_ = 7;
};

void drive_link(const uint8_t* data, size_t size) {
  static std::vector<uint8_t> buf(40000);
  auto* link = new links::RemoteLink(new InputTransport(data, size), links::RemoteOptions{1, 1});
  if (link->open() == ddi::Status::ok) {
    uint32_t v = 0;
    bool irq = false;
    links::FlashInfo fi;
    link->read32(0xF00F0000u, &v);
    link->write32(0x100, 1);
    link->flush();
    link->burst_read(0, buf.data(), 20000);
    link->burst_write(0, buf.data(), 20000);
    link->wait_irq(0, &irq);
    link->flash_info(&fi);
    link->flash_read(0, buf.data(), 100);
    link->flash_write(0, buf.data(), 100);
    link->flash_activate(1, 100, 0, &v);
    link->reset();
    ddi::DeviceState st;
    const ddi::DeviceWait wait{1, 7, 1000};
    link->write32(0x100, 2);
    link->wait_idle(wait, &st);
    link->submit_vb(0x1000, buf.data(), 64, &wait, &st);
    const uint32_t regs[3] = {0xF0000100u, 0xF0000104u, 0xF0000108u};
    uint32_t values[3];
    link->read_multi(regs, 3, values);
  }
  delete link;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  decode_stream(data, size);
  drive_link(data, size);
  const std::vector<uint8_t> sealed = wire_fuzz::with_valid_crcs(data, size);
  decode_stream(sealed.data(), sealed.size());
  drive_link(sealed.data(), sealed.size());
  return 0;
}

// usb: spec options (one table: ranges, hex IDs, serial) and the port path
// text the listing and error messages use.
#include <gtest/gtest.h>

#include <string>

#include "links/usb.h"

namespace {

using links::usb::UsbSpec;

ddi::Status parse(const char* options, UsbSpec* spec, std::string* err) {
  char buf[256];
  const ddi::Status s = links::usb::parse_usb_spec(options, spec, buf, sizeof buf);
  *err = buf;
  return s;
}

TEST(UsbSpec, EmptyOptionsGiveTheDocumentedDefaults) {
  UsbSpec s;
  std::string err;
  ASSERT_EQ(parse("", &s, &err), ddi::Status::ok) << err;
  EXPECT_EQ(s.vid, 0x1209);
  EXPECT_EQ(s.pid, 0x0002);
  EXPECT_STREQ(s.serial, "");
  const links::RemoteOptions remote_defaults;
  EXPECT_EQ(s.remote.timeout_ms, remote_defaults.timeout_ms);
  EXPECT_EQ(s.remote.retries, remote_defaults.retries);
}

TEST(UsbSpec, EveryOptionIsParsed) {
  UsbSpec s;
  std::string err;
  ASSERT_EQ(parse("vid=0x1d50,pid=6172,serial=ED-0042,timeout_ms=250,retries=0", &s, &err), ddi::Status::ok) << err;
  EXPECT_EQ(s.vid, 0x1d50);
  EXPECT_EQ(s.pid, 0x6172) << "IDs are hex with or without 0x, as lsusb prints them";
  EXPECT_STREQ(s.serial, "ED-0042");
  EXPECT_EQ(s.remote.timeout_ms, 250u) << "RemoteLink's options reach the USB spec through parse_remote_option";
  EXPECT_EQ(s.remote.retries, 0u);
}

TEST(UsbSpec, BadOptionsAreNamed) {
  UsbSpec s;
  s.vid = 0x4242;
  std::string err;
  EXPECT_EQ(parse("vid=0x10000", &s, &err), ddi::Status::invalid_argument);
  EXPECT_NE(err.find("vid=0x10000"), std::string::npos) << err;
  EXPECT_EQ(s.vid, 0x4242) << "a failed parse leaves the spec alone";
  EXPECT_EQ(parse("timeout_ms=0", &s, &err), ddi::Status::invalid_argument);
  EXPECT_NE(err.find("timeout_ms"), std::string::npos) << err;
  EXPECT_EQ(parse("retries=-1", &s, &err), ddi::Status::invalid_argument);
  EXPECT_EQ(parse("pid=12g", &s, &err), ddi::Status::invalid_argument);
  EXPECT_EQ(parse("serial=", &s, &err), ddi::Status::invalid_argument);
  EXPECT_EQ(parse("speed=high", &s, &err), ddi::Status::invalid_argument);
  EXPECT_NE(err.find("unknown option 'speed'"), std::string::npos) << err;
  EXPECT_NE(err.find("serial="), std::string::npos) << "the message lists what is known: " << err;
  EXPECT_EQ(parse("vid", &s, &err), ddi::Status::invalid_argument);
  EXPECT_NE(err.find("no '=value'"), std::string::npos) << err;
  EXPECT_EQ(parse("vid=1,,pid=2", &s, &err), ddi::Status::invalid_argument);
}

TEST(UsbSpec, EveryParseErrorSaysItIsTheUsbSpec) {
  UsbSpec s;
  std::string err;
  for (const char* bad : {"vid=0x10000", "pid=12g", "serial=", "speed=high", "vid", "vid=1,,pid=2", "timeout_ms=0",
                          "retries=-1", "retries=99"}) {
    EXPECT_EQ(parse(bad, &s, &err), ddi::Status::invalid_argument) << bad;
    EXPECT_EQ(err.rfind("usb: ", 0), 0u) << bad << " -> " << err;
  }
  EXPECT_EQ(parse("timeout_ms=0", &s, &err), ddi::Status::invalid_argument);
  EXPECT_EQ(err, "usb: timeout_ms=0: expected a whole number in 1..60000");
}

TEST(UsbSpec, PortPathIsWrittenAsSysfsNamesIt) {
  links::usb::UsbBoardId id;
  id.bus = 3;
  id.port_depth = 3;
  id.ports[0] = 1;
  id.ports[1] = 4;
  id.ports[2] = 2;
  char out[32];
  links::usb::format_port_path(id, out, sizeof out);
  EXPECT_STREQ(out, "3-1.4.2");
  id.port_depth = 0;
  links::usb::format_port_path(id, out, sizeof out);
  EXPECT_STREQ(out, "3-0");
  id.port_depth = 3;
  links::usb::format_port_path(id, out, 4);
  EXPECT_STREQ(out, "3-1");
}

}  // namespace

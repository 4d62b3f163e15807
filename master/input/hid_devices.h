#pragma once
// HID devices through a small backend interface (hidapi on the machine, a test double in the
// tests), and a device that comes and goes: it is opened when it appears, read without
// blocking every frame, and when it disappears there is one warning and navigation goes on
// without it until it is back.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fc {

struct HidDeviceInfo {
  std::string path;
  std::uint16_t vendor = 0, product = 0;
  std::string serial, product_name;
  int interface_number = -1;
  std::uint16_t usage_page = 0, usage = 0;  // 0 where the platform does not say (Linux hidraw often)
};

class HidHandle {
 public:
  virtual ~HidHandle() = default;
  // One input report into `buffer` without waiting: its size, 0 when none is pending, -1 when
  // the device is gone.
  virtual int read(std::uint8_t* buffer, std::size_t size) = 0;
};

class HidBackend {
 public:
  virtual ~HidBackend() = default;
  virtual std::vector<HidDeviceInfo> enumerate() = 0;
  // Null when the device cannot be opened; `why` then says why (permissions, busy).
  virtual std::unique_ptr<HidHandle> open(const HidDeviceInfo& device, std::string& why) = 0;
};

// hidapi (the hidraw backend); throws std::runtime_error when hidapi cannot start.
std::unique_ptr<HidBackend> make_hidapi_backend();

// Which devices a configured device accepts.
struct HidMatch {
  std::vector<std::uint16_t> vendors;  // any of these (empty: any)
  std::uint16_t product = 0;           // 0: any
  std::string serial;                  // empty: any
  std::string kind;                    // for messages: "SpaceMouse", "gamepad"
  bool accepts(const HidDeviceInfo& d) const;
};

// The udev rule that lets a user open `vendor`'s hidraw devices (the README has it too).
std::string udev_rule_for(std::uint16_t vendor);

class HotplugDevice {
 public:
  using Clock = std::chrono::steady_clock;
  using Log = std::function<void(const std::string&)>;
  HotplugDevice(HidBackend& backend, HidMatch match, Log log, double rescan_seconds = 1.0);

  // Reads every pending report (each handed to `on_report`), opening the device when it has
  // appeared (at most every rescan interval) and letting it go when it has disappeared.
  void poll(Clock::time_point now, const std::function<void(const std::uint8_t*, std::size_t)>& on_report);
  bool connected() const { return handle_ != nullptr; }

 private:
  void try_open(Clock::time_point now);

  HidBackend& backend_;
  HidMatch match_;
  Log log_;
  std::chrono::duration<double> rescan_;
  std::unique_ptr<HidHandle> handle_;
  std::string name_;
  std::optional<Clock::time_point> last_scan_;
  bool said_missing_ = false, said_permission_ = false;
  int connects_ = 0;
};

}  // namespace fc

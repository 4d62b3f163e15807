#include "master/input/hid_devices.h"

#include <algorithm>
#include <cstdio>
#include <cwchar>
#include <stdexcept>

#include <hidapi/hidapi.h>

namespace fc {

namespace {

std::string narrow(const wchar_t* w) {
  std::string s;
  if (!w) return s;
  for (; *w; ++w) s += *w < 128 ? char(*w) : '?';
  return s;
}

class HidapiHandle final : public HidHandle {
 public:
  explicit HidapiHandle(hid_device* d) : device_(d) { hid_set_nonblocking(device_, 1); }
  ~HidapiHandle() override { hid_close(device_); }
  int read(std::uint8_t* buffer, std::size_t size) override { return hid_read(device_, buffer, size); }

 private:
  hid_device* device_;
};

class HidapiBackend final : public HidBackend {
 public:
  HidapiBackend() {
    if (hid_init() != 0) throw std::runtime_error("hidapi: hid_init failed");
  }
  ~HidapiBackend() override { hid_exit(); }
  std::vector<HidDeviceInfo> enumerate() override {
    std::vector<HidDeviceInfo> out;
    hid_device_info* list = hid_enumerate(0, 0);
    for (hid_device_info* d = list; d; d = d->next) {
      HidDeviceInfo i;
      i.path = d->path ? d->path : "";
      i.vendor = d->vendor_id;
      i.product = d->product_id;
      i.serial = narrow(d->serial_number);
      i.product_name = narrow(d->product_string);
      i.interface_number = d->interface_number;
      i.usage_page = d->usage_page;
      i.usage = d->usage;
      out.push_back(std::move(i));
    }
    hid_free_enumeration(list);
    return out;
  }
  std::unique_ptr<HidHandle> open(const HidDeviceInfo& device, std::string& why) override {
    hid_device* d = hid_open_path(device.path.c_str());
    if (!d) {
      const std::string node = device.path;
      std::FILE* f = std::fopen(node.c_str(), "rb");
      why = f ? "it is busy or not a HID input interface" : "no permission to open " + node;
      if (f) std::fclose(f);
      return nullptr;
    }
    return std::make_unique<HidapiHandle>(d);
  }
};

}  // namespace

std::unique_ptr<HidBackend> make_hidapi_backend() { return std::make_unique<HidapiBackend>(); }

bool HidMatch::accepts(const HidDeviceInfo& d) const {
  if (!vendors.empty() && std::find(vendors.begin(), vendors.end(), d.vendor) == vendors.end()) return false;
  if (product && d.product != product) return false;
  if (!serial.empty() && d.serial != serial) return false;
  // Where the platform names the usage page, only generic-desktop interfaces (0x01) report axes.
  return d.usage_page == 0 || d.usage_page == 0x01;
}

std::string udev_rule_for(std::uint16_t vendor) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "%04x", vendor);
  return std::string("KERNEL==\"hidraw*\", ATTRS{idVendor}==\"") + hex + "\", MODE=\"0660\", TAG+=\"uaccess\" in /etc/udev/rules.d/70-flowcave.rules";
}

HotplugDevice::HotplugDevice(HidBackend& backend, HidMatch match, Log log, double rescan_seconds)
    : backend_(backend), match_(std::move(match)), log_(std::move(log)), rescan_(rescan_seconds) {}

void HotplugDevice::try_open(Clock::time_point now) {
  if (last_scan_ && now - *last_scan_ < rescan_) return;
  last_scan_ = now;
  std::string refused;
  std::uint16_t refused_vendor = 0;
  // Wireless receivers and multi-interface devices list several entries: try each, those that
  // say they are a multi-axis controller or joystick (generic desktop usages 4, 5, 8) first.
  std::vector<HidDeviceInfo> candidates;
  for (const HidDeviceInfo& d : backend_.enumerate())
    if (match_.accepts(d)) candidates.push_back(d);
  auto rank = [](const HidDeviceInfo& d) { return d.usage_page == 0x01 && (d.usage == 4 || d.usage == 5 || d.usage == 8) ? 0 : 1; };
  std::stable_sort(candidates.begin(), candidates.end(), [&](const HidDeviceInfo& a, const HidDeviceInfo& b) { return rank(a) < rank(b); });
  for (const HidDeviceInfo& d : candidates) {
    std::string why;
    if (std::unique_ptr<HidHandle> h = backend_.open(d, why)) {
      handle_ = std::move(h);
      name_ = d.product_name.empty() ? match_.kind : d.product_name;
      ++connects_;
      log_(match_.kind + ": using " + name_ + (connects_ > 1 ? " again" : "") + " (" + d.path + ")");
      said_missing_ = said_permission_ = false;
      return;
    }
    if (refused.empty()) refused = why, refused_vendor = d.vendor;
  }
  if (!refused.empty() && !said_permission_) {
    log_(match_.kind + ": found but cannot open it: " + refused + "; a udev rule fixes permissions: " + udev_rule_for(refused_vendor));
    said_permission_ = true;
  } else if (refused.empty() && !said_missing_) {
    log_(match_.kind + ": not connected; going on without it, and picking it up when it appears");
    said_missing_ = true;
  }
}

void HotplugDevice::poll(Clock::time_point now, const std::function<void(const std::uint8_t*, std::size_t)>& on_report) {
  if (!handle_) try_open(now);
  if (!handle_) return;
  std::uint8_t buffer[64];
  for (int reports = 0; reports < 256; ++reports) {  // what piled up since the last frame
    const int n = handle_->read(buffer, sizeof buffer);
    if (n == 0) return;
    if (n < 0) {
      handle_.reset();
      last_scan_ = now;
      said_missing_ = true;
      log_(match_.kind + ": " + name_ + " disconnected; going on without it");
      return;
    }
    on_report(buffer, std::size_t(n));
  }
}

}  // namespace fc

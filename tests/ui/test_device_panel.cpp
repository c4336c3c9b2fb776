// The device panel's choices without drawing: they follow each new connection (what the
// command line or the panel started), the user's edits stand until the next one, and
// Connect asks for exactly what the choices say, a UM7's setup included.
#include <doctest/doctest.h>

#include "armtracker/ui/panels.hpp"

namespace armtracker {

TEST_CASE("device panel: choices follow the running source, Connect asks for what they say") {
  ui::DeviceView view;
  view.ports = {"/dev/ttyACM0", "/tmp/vdev/tty"};
  view.source.kind = ui::SourceKind::kSerial;
  view.source.path = "/tmp/vdev/tty";
  view.source.device.protocol = device::WireProtocol::kUm7;
  view.source.device.um7_setup.broadcast = device::um7::Broadcast::kRaw;
  view.source.device.um7_setup.rate_hz = 50;
  view.source.device.um7_setup.baud = 230400;
  view.connects = 1;
  ui::DevicePanelState state;
  ui::syncDevicePanel(view, state);
  CHECK(state.kind == static_cast<int>(ui::SourceKind::kSerial));
  CHECK(state.port == 1);
  CHECK(state.protocol == 1);
  CHECK(state.um7_broadcast == static_cast<int>(device::um7::Broadcast::kRaw));
  CHECK(state.um7_rate_hz == 50);
  CHECK(ui::kUm7Bauds[state.um7_baud - 1] == 230400);
  const ui::SourceRequest again = ui::deviceRequest(view, state);
  CHECK(again.kind == ui::SourceKind::kSerial);
  CHECK(again.path == "/tmp/vdev/tty");
  CHECK(again.device.protocol == device::WireProtocol::kUm7);
  CHECK(again.device.um7_setup.broadcast == device::um7::Broadcast::kRaw);
  CHECK(again.device.um7_setup.rate_hz == 50);
  CHECK(again.device.um7_setup.baud == std::optional<unsigned>(230400));

  // The user's edits stand while the same connection runs ...
  state.um7_broadcast = 4;  // keep the UM7's rates
  state.um7_baud = 0;       // stay at the port's rate
  state.port = 0;
  ui::syncDevicePanel(view, state);
  const ui::SourceRequest edited = ui::deviceRequest(view, state);
  CHECK_FALSE(edited.device.um7_setup.broadcast.has_value());
  CHECK_FALSE(edited.device.um7_setup.baud.has_value());
  CHECK(edited.path == "/dev/ttyACM0");
  // ... and a new connection (a replay, say) resets them to what now runs.
  view.source = {ui::SourceKind::kReplay, "session.csv"};
  view.connects = 2;
  ui::syncDevicePanel(view, state);
  CHECK(state.kind == static_cast<int>(ui::SourceKind::kReplay));
  CHECK(state.protocol == 0);
  const ui::SourceRequest replay = ui::deviceRequest(view, state);
  CHECK(replay.path == "session.csv");
  CHECK(replay.device.protocol == device::WireProtocol::kTrackerLink);
}

}  // namespace armtracker

#pragma once
// SIGINT/SIGTERM end recording and playback cleanly (the file gets its summary and footer).
namespace vtt::bag {

void install_signal_handlers();
bool stop_requested();

}  // namespace vtt::bag

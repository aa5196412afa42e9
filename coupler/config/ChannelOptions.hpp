#pragma once
// The transport settings of a scene's `coupler:` block: the coupler and every participant open
// their channels with the same ones.
#include "coupler/config/Scene.hpp"
#include "common/transport/Channel.hpp"

namespace systole::config {

inline transport::ChannelOptions channelOptions(const CouplerSettings& coupler) {
  transport::ChannelOptions options;
  options.maxPayload = static_cast<std::size_t>(coupler.maxFrameMiB) << 20;
  options.heartbeat = coupler.heartbeat;
  options.peerTimeout = coupler.peerTimeout;
  options.firstFrameTimeout = coupler.connectTimeout;
  return options;
}

} // namespace systole::config

#include "fahv/transport/network.hpp"

#include <arpa/inet.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netdb.h>
#include <sys/socket.h>

#include <cstdlib>
#include <cstring>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <stdexcept>

#include "fahv/transport/ack_transport.hpp"
#include "fahv/transport/loopback_transport.hpp"

namespace fahv::transport {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Participants per host and domain that loopback / initial-peer discovery
// reaches (participant ids 0 .. kMaxParticipantsPerHost-1): four nodes per
// flight, several flights and observers.
constexpr std::uint32_t kMaxParticipantsPerHost = 32;
// The well-known GUID prefix of discovery server 0 (`fastdds discovery -i 0`).
constexpr const char* kServerZeroPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

// IPv4 address of `host` (a name or a dotted quad); throws naming `option`.
std::string resolve_ipv4(const std::string& host, const std::string& option) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &res);
  if (rc != 0 || res == nullptr) {
    throw std::invalid_argument(option + " '" + host +
                                "': expected a host name or IPv4 address that resolves (" +
                                ::gai_strerror(rc) + ")");
  }
  char buf[INET_ADDRSTRLEN] = {};
  const auto* sin = reinterpret_cast<const sockaddr_in*>(res->ai_addr);
  ::inet_ntop(AF_INET, &sin->sin_addr, buf, sizeof buf);
  ::freeaddrinfo(res);
  return buf;
}

struct HostPort {
  std::string host;
  std::uint16_t port;
};

HostPort parse_server(const std::string& text) {
  const std::string option = "--discovery-server";
  const auto colon = text.rfind(':');
  HostPort hp{text, kDefaultDiscoveryServerPort};
  if (colon != std::string::npos) {
    hp.host = text.substr(0, colon);
    const std::string p = text.substr(colon + 1);
    char* end = nullptr;
    const long v = std::strtol(p.c_str(), &end, 10);
    if (p.empty() || *end != '\0' || v < 1 || v > 65535) {
      throw std::invalid_argument(option + " '" + text +
                                  "': expected ADDR[:PORT] with PORT in 1..65535");
    }
    hp.port = static_cast<std::uint16_t>(v);
  }
  if (hp.host.empty()) throw std::invalid_argument(option + " '" + text + "': no address");
  hp.host = resolve_ipv4(hp.host, option);
  return hp;
}

rtps::Locator_t udp_locator(const std::string& ip, std::uint16_t port = 0) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(l, ip);
  l.port = port;
  return l;
}

}  // namespace

std::string describe_network(const NetworkOptions& o) {
  if (o.local_only()) return "this host only (UDPv4 on 127.0.0.1, unicast discovery, no multicast)";
  std::string out;
  if (!o.peers.empty()) {
    out += "initial peers";
    for (const auto& p : o.peers) out += " " + p;
  }
  if (!o.discovery_server.empty())
    out += std::string(out.empty() ? "" : "; ") + "discovery server " + o.discovery_server;
  if (o.multicast) out += std::string(out.empty() ? "" : "; ") + "multicast discovery";
  return out + " (UDPv4, every interface)";
}

void check_network(const NetworkOptions& o) {
  for (const auto& p : o.peers) resolve_ipv4(p, "--peers");
  if (!o.discovery_server.empty()) parse_server(o.discovery_server);
}

void apply_network(dds::DomainParticipantQos& pq, const NetworkOptions& o, int domain_id,
                   std::shared_ptr<AckLedger> acks) {
  // UDPv4 only. Fast DDS's shared-memory transport runs a port health check
  // (up to 1 s) when it sends to a process that died, which stalled a peer's
  // publish and its announcements after a kill -9 (so a live node looked
  // dropped); on loopback UDP is as fast here and sends never block on a dead
  // reader. It also leaves no /dev/shm segments behind a crashed node.
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->maxInitialPeersRange = kMaxParticipantsPerHost;
  std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> transport = udp;
  if (acks) transport = std::make_shared<AckTrackingDescriptor>(udp, std::move(acks));
  auto& builtin = pq.wire_protocol().builtin;
  pq.transport().use_builtin_transports = false;
  builtin.initialPeersList.clear();
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  pq.wire_protocol().default_multicast_locator_list.clear();
  pq.wire_protocol().default_unicast_locator_list.clear();

  if (o.local_only()) {
    // Loopback only: every socket on 127.0.0.1; an explicit unicast locator
    // list keeps Fast DDS from adding its multicast discovery locator. The
    // locator map after it reaches participants of this host that announce
    // another of its addresses (ROS 2 Jazzy's, loopback_transport.hpp).
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    builtin.initialPeersList.push_back(udp_locator("127.0.0.1"));
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator("127.0.0.1"));
    pq.wire_protocol().default_unicast_locator_list.push_back(udp_locator("127.0.0.1"));
    pq.transport().user_transports.push_back(transport);
    pq.transport().user_transports.push_back(std::make_shared<LocalhostLocatorMapDescriptor>());
    return;
  }
  pq.transport().user_transports.push_back(transport);
  if (!o.multicast) {
    // Unicast on every interface (0.0.0.0 expands to each one), no multicast.
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator("0.0.0.0"));
    pq.wire_protocol().default_unicast_locator_list.push_back(udp_locator("0.0.0.0"));
  }
  if (!o.peers.empty()) {
    builtin.initialPeersList.push_back(udp_locator("127.0.0.1"));
    for (const auto& p : o.peers) {
      builtin.initialPeersList.push_back(udp_locator(resolve_ipv4(p, "--peers")));
    }
    if (o.multicast) {
      // Explicit initial peers replace Fast DDS's default multicast one: add it
      // back (SPDP multicast port PB + DG * domain = 7400 + 250 * domain).
      builtin.initialPeersList.push_back(
          udp_locator("239.255.0.1", static_cast<std::uint16_t>(7400 + 250 * domain_id)));
    }
  }
  if (!o.discovery_server.empty()) {
    const HostPort hp = parse_server(o.discovery_server);
    rtps::RemoteServerAttributes server;
    server.ReadguidPrefix(kServerZeroPrefix);
    server.metatrafficUnicastLocatorList.push_back(udp_locator(hp.host, hp.port));
    auto& discovery = builtin.discovery_config;
    discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers.push_back(server);
  }
}

}  // namespace fahv::transport

#pragma once
// Where a participant's traffic goes. By default a flight is local to this
// host: UDPv4 on the loopback interface only (interface whitelist 127.0.0.1),
// discovery by unicast to 127.0.0.1, no multicast, so no node opens a socket
// on an external interface. Reaching other hosts is an explicit choice:
//   peers             initial peers (host names or IPv4 addresses), unicast
//                     discovery; data on every interface
//   discovery_server  ADDR[:PORT] of a Fast DDS discovery server (`fastdds
//                     discovery -i 0 -l ADDR -p PORT`), this participant its client
//   multicast         also SPDP multicast discovery on every interface (the
//                     Fast DDS default, what ROS 2 tools use out of the box)
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace fahv::transport {

class AckLedger;

inline constexpr std::uint16_t kDefaultDiscoveryServerPort = 11811;

struct NetworkOptions {
  std::vector<std::string> peers;
  std::string discovery_server;
  bool multicast = false;
  bool local_only() const { return peers.empty() && discovery_server.empty() && !multicast; }
};

// One line for logs: "this host only (UDPv4 on 127.0.0.1, no multicast)", ...
std::string describe_network(const NetworkOptions& options);

// Checks the options (peer names resolve to IPv4, the server is ADDR[:PORT]);
// throws std::invalid_argument naming the option, the value and what is expected.
void check_network(const NetworkOptions& options);

// Sets the participant's transports, locators and discovery accordingly. With
// `acks`, the UDPv4 transport keeps the ACKNACKs it receives for the writers
// `acks` tracks (ack_transport.hpp).
void apply_network(eprosima::fastdds::dds::DomainParticipantQos& qos, const NetworkOptions& options,
                   int domain_id, std::shared_ptr<AckLedger> acks = nullptr);

}  // namespace fahv::transport

#pragma once
// The UDPv4 transport of a participant, read on the way in: every datagram it
// receives goes on to Fast DDS unchanged, after its ACKNACK submessages for
// the writers the participant tracks are kept in an AckLedger. What is sent
// is not touched.
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <memory>

#include "fahv/transport/ack_ledger.hpp"

namespace fahv::transport {

class AckTrackingDescriptor final : public eprosima::fastdds::rtps::ChainingTransportDescriptor {
 public:
  AckTrackingDescriptor(std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> udp,
                        std::shared_ptr<AckLedger> ledger);
  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;
  const std::shared_ptr<AckLedger>& ledger() const { return ledger_; }

 private:
  std::shared_ptr<AckLedger> ledger_;
};

}  // namespace fahv::transport

#include "fahv/transport/ack_transport.hpp"

#include <fastdds/rtps/network/SenderResource.h>
#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/TransportReceiverInterface.h>

namespace fahv::transport {
namespace frtps = eprosima::fastdds::rtps;

namespace {

class AckTrackingTransport final : public frtps::ChainingTransport {
 public:
  explicit AckTrackingTransport(const AckTrackingDescriptor& d)
      : ChainingTransport(d), descriptor_(d) {}

  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
            const eprosima::fastrtps::rtps::octet* send_buffer, std::uint32_t send_buffer_size,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override {
    return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                     destination_locators_end, timeout);
  }

  void receive(frtps::TransportReceiverInterface* next_receiver,
               const eprosima::fastrtps::rtps::octet* receive_buffer,
               std::uint32_t receive_buffer_size,
               const eprosima::fastrtps::rtps::Locator_t& local_locator,
               const eprosima::fastrtps::rtps::Locator_t& remote_locator) override {
    AckLedger& ledger = *descriptor_.ledger();
    for_each_acknack({receive_buffer, receive_buffer_size},
                     [&](const AckNack& a) { ledger.record(a); });
    next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator,
                                  remote_locator);
  }

 private:
  AckTrackingDescriptor descriptor_;
};

}  // namespace

AckTrackingDescriptor::AckTrackingDescriptor(
    std::shared_ptr<frtps::TransportDescriptorInterface> udp, std::shared_ptr<AckLedger> ledger)
    : ChainingTransportDescriptor(std::move(udp)), ledger_(std::move(ledger)) {}

frtps::TransportInterface* AckTrackingDescriptor::create_transport() const {
  return new AckTrackingTransport(*this);
}

}  // namespace fahv::transport

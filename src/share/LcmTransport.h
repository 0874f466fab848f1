// pShare's frames over LCM (udpm or tcpq, by the endpoint's URL). One lcm_t per URL, made
// on first use; one receive thread polls the instances that have subscriptions. LCM itself
// stays inside LcmTransport.cpp.
#pragma once

#include <memory>

#include "ShareTransport.h"

class LcmTransport : public ShareTransport {
 public:
  LcmTransport();
  ~LcmTransport() override;  // stops the receive thread, closes every instance
  LcmTransport(const LcmTransport&) = delete;
  LcmTransport& operator=(const LcmTransport&) = delete;

  bool publish(const LcmEndpoint& to, std::string_view bytes, std::string& error) override;
  bool subscribe(const LcmEndpoint& what, std::string& error) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

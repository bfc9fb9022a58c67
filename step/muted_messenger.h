#pragma once
/// \file muted_messenger.h
/// Private to step/: OpenCASCADE's default messenger prints what its translators find ("**** ERR
/// StepFile : …", in colour, on stdout) before SpiralCool says it in its own one line. While a
/// MutedMessenger lives, the messenger has no printers; the ones before are restored after.

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_SequenceOfPrinters.hxx>

namespace spiralcool {

class MutedMessenger {
 public:
  MutedMessenger() : messenger_(Message::DefaultMessenger()), printers_(messenger_->Printers()) {
    messenger_->ChangePrinters().Clear();
  }
  ~MutedMessenger() { messenger_->ChangePrinters() = printers_; }
  MutedMessenger(const MutedMessenger&) = delete;
  MutedMessenger& operator=(const MutedMessenger&) = delete;

 private:
  Handle(Message_Messenger) messenger_;
  Message_SequenceOfPrinters printers_;
};

}  // namespace spiralcool

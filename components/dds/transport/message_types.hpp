#pragma once
/// Every message type the transport carries: VTT_DDS_FOR_EACH_MESSAGE_TYPE(X), the list of
/// dds/messages/message_types.hpp. Writer<T> and Reader<T> link only for these: each backend
/// and endpoint_factory.cpp instantiate their templates from that one list.
#include "dds/messages/message_types.hpp"

# The live robot link: line-oriented TCP source and server with bounded waits.
add_library(amloc_net
  interrupt.cc
  reconnecting_source.cc
  tcp_link.cc
)
target_link_libraries(amloc_net PUBLIC amloc_common amloc_logs)

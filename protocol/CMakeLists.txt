# protocol/: frames, messages, the FIFO channel and the DCI carriers between towtank and
# suggar_like (docs/protocol.md). No physics: it depends on shared/ only.
add_library(towtank_protocol STATIC frame.cpp messages.cpp fifo_channel.cpp dci_blob.cpp carrier.cpp)
target_include_directories(towtank_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(towtank_protocol PUBLIC towtank_shared PRIVATE towtank_warnings rt)

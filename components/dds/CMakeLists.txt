# transport: vendor-neutral API, fastdds/ and cyclonedds/ backends

# layer

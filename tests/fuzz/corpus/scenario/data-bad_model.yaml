head: ./bad_head
duration: 1

head: bad_head.xml
duration: 1

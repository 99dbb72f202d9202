# A head file that does not exist.
head: models/heads/no_such_head.xml
duration: 1

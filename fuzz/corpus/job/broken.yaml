job: [unterminated
workers: {name: 

domain: {square: 50}
team: {count: 3}
#set sensing.range=10
#set radio={range: 20, loss: 0.1}
